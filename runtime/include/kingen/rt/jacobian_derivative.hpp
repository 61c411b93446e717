// The Jacobian's time derivative applied to the joint rates, Jdot(q, qdot) qdot, by a recursion over the motions.
#pragma once

#include "kingen/rt/jacobian.hpp"  // Vector6d
#include "kingen/rt/model.hpp"

#include <Eigen/Core>

namespace kingen::rt {

// [a; alpha] in world coordinates, rows as in Jacobian: the linear acceleration of the frame origin
// (of the point) and the frame's angular acceleration at qddot = 0, so that [pddot; omegadot] =
// J qddot + Jdot qdot. Computed in one pass from the world along the motions to the frame, not by
// differencing J. Allocates nothing; sizes and the index are only asserted.
Vector6d frame_jacobian_dot_qdot(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdot, int frame);
Vector6d point_jacobian_dot_qdot(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdot, int point);

}  // namespace kingen::rt
