// Singularity measures from Eigen's two-sided Jacobi SVD, accurate even for tiny singular values.
#include "kingen/rt/singularity.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <limits>

namespace kingen::rt {

namespace {

double tolerance_for(const Eigen::VectorXd& sigma, const Eigen::Ref<const Eigen::MatrixXd>& J) {
    const double largest = sigma.size() > 0 ? sigma[0] : 0.0;
    return static_cast<double>(std::max(J.rows(), J.cols())) * std::numeric_limits<double>::epsilon() * largest;
}

int count_above(const Eigen::VectorXd& sigma, double tolerance) {
    return static_cast<int>((sigma.array() > tolerance).count());
}

}  // namespace

Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXd>& J) {
    return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();  // sorted, largest first
}

double rank_tolerance(const Eigen::Ref<const Eigen::MatrixXd>& J) { return tolerance_for(singular_values(J), J); }

int rank(const Eigen::Ref<const Eigen::MatrixXd>& J) {
    const Eigen::VectorXd sigma = singular_values(J);
    return count_above(sigma, tolerance_for(sigma, J));
}

int rank(const Eigen::Ref<const Eigen::MatrixXd>& J, double tolerance) {
    return count_above(singular_values(J), tolerance);
}

double smallest_singular_value(const Eigen::Ref<const Eigen::MatrixXd>& J) {
    const Eigen::VectorXd sigma = singular_values(J);
    return sigma.size() > 0 ? sigma[sigma.size() - 1] : 0.0;
}

double manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J) { return singular_values(J).prod(); }

bool is_singular(const Eigen::Ref<const Eigen::MatrixXd>& J) { return rank(J) < std::min(J.rows(), J.cols()); }

bool is_singular(const Eigen::Ref<const Eigen::MatrixXd>& J, double tolerance) {
    return rank(J, tolerance) < std::min(J.rows(), J.cols());
}

}  // namespace kingen::rt
