// Geometric Jacobians J = [J_v; J_omega] of frame origins and points, numerically (lecture 5.4).
#pragma once

#include "kingen/rt/data.hpp"
#include "kingen/rt/model.hpp"

#include <Eigen/Core>

namespace kingen::rt {

// Rows v_x v_y v_z omega_x omega_y omega_z, one column per joint: [v; omega] = J qdot.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Vector6d = Eigen::Matrix<double, 6, 1>;  // [v; omega], a twist

// World coordinates. Every elementary motion whose amount has a term c * q[j] adds to column j
// (so coupled joints sum their motions): a rotation about the world axis z through the current
// origin o adds c [z x (p - o); z], a translation along the world direction e adds c [e; 0].
// Joints that do not move the frame give zero columns.
// Hot path: evaluates forward_kinematics into data first (data then holds the poses at q), then
// allocates nothing; q.size() == model.dof(), J.cols() == model.dof(), data built from model and
// the index are only asserted.
void frame_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                    Eigen::Ref<Jacobian> J);
void point_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int point,
                    Eigen::Ref<Jacobian> J);

// The same Jacobians in the coordinates of the frame ("body" Jacobian; for a point, of the point's
// frame): [R^T J_v; R^T J_omega] with R the frame's rotation. Hot path as above.
void frame_body_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                         Eigen::Ref<Jacobian> J);
void point_body_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q, int point,
                         Eigen::Ref<Jacobian> J);

// One-off checked evaluations (they allocate): throw std::invalid_argument if the model is invalid,
// q has the wrong size or the index is out of range.
Jacobian jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int frame);
Jacobian point_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int point);
Jacobian body_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int frame);
Jacobian point_body_jacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, int point);

}  // namespace kingen::rt
