// Numeric forward kinematics: every frame's pose and every point's position in world coordinates.
#pragma once

#include "kingen/rt/data.hpp"
#include "kingen/rt/model.hpp"

#include <Eigen/Core>

namespace kingen::rt {

// The 4x4 transform of one elementary motion by the given amount: Rot(axis, amount) or Trl(axis * amount).
Eigen::Matrix4d elementary_transform(const Motion& motion, double amount);

// Fills data.poses with H_world^frame (world = identity; a frame is its parent times its motions,
// left to right) and data.positions with d + R p (2.22) of each point's frame.
// Hot path: no allocation, no exceptions; q.size() == model.dof() and data built from model are
// only asserted.
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

// As forward_kinematics, for the front end: throws std::invalid_argument if the model is invalid,
// data was not built from it, or q has the wrong size.
void forward_kinematics_checked(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

// One-off checked evaluations (they allocate a Data); throw std::invalid_argument on a bad index too.
Eigen::Matrix4d pose(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int frame);
Eigen::Vector3d position(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int point);

}  // namespace kingen::rt
