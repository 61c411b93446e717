// Angular and linear velocities of frames and points (lecture 2.36-2.47), by composing relative velocities.
#pragma once

#include "kingen/rt/model.hpp"

#include <Eigen/Core>

namespace kingen::rt {

// All in world coordinates, along q(t) with dq/dt = qdot. Each frame's velocity relative to its
// parent is composed with the parent's: omega_0^n = omega_0^1 + R_0^1 omega_1^2 + ... (2.45-2.47),
// ddot_0^n by (2.41). They do not use the Jacobians, so they check them: they equal J qdot.
// They allocate nothing; sizes and the index are only asserted.

// omega_0^frame, so that Rdot R^T = S(omega) = skew(omega) (2.36-2.38).
Eigen::Vector3d angular_velocity(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdot, int frame);
// d/dt of the frame's origin d_0^frame.
Eigen::Vector3d origin_velocity(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qdot, int frame);
// (2.42): pdot_0 = ddot_0^1 + omega_0^1 x (R_0^1 p_1) for the point p_1 fixed in its frame 1.
Eigen::Vector3d point_velocity(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qdot, int point);

}  // namespace kingen::rt
