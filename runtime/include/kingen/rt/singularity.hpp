// Singularity measures of a Jacobian from its singular values (formula collection 5.5).
#pragma once

#include <Eigen/Core>

namespace kingen::rt {

// For any m x n matrix J (a 6 x n Jacobian or a block of one); each call computes one SVD
// (Eigen::JacobiSVD) and allocates.

// The min(m, n) singular values, largest first.
Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXd>& J);

// The default rank tolerance max(m, n) * machine epsilon * sigma_max: the rounding error of the
// singular values of a backward-stable SVD (the choice of NumPy's matrix_rank and MATLAB's rank).
double rank_tolerance(const Eigen::Ref<const Eigen::MatrixXd>& J);

// The number of singular values above the tolerance (by default rank_tolerance(J)).
int rank(const Eigen::Ref<const Eigen::MatrixXd>& J);
int rank(const Eigen::Ref<const Eigen::MatrixXd>& J, double tolerance);

// sigma_min, the distance of J from the nearest rank-deficient matrix (0 if m or n is 0).
double smallest_singular_value(const Eigen::Ref<const Eigen::MatrixXd>& J);

// The product of the singular values: Yoshikawa's sqrt(det(J J^T)) for m <= n; for m > n, where
// that determinant vanishes identically, sqrt(det(J^T J)).
double manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J);

// The lecture's criterion rank J < min(6, n), for m x n: rank J < min(m, n).
bool is_singular(const Eigen::Ref<const Eigen::MatrixXd>& J);
bool is_singular(const Eigen::Ref<const Eigen::MatrixXd>& J, double tolerance);

}  // namespace kingen::rt
