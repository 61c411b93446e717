// The kernel builders: one straight-line program per generated function (pose, position, Jacobians, J̇·q̇,
// orientations, loop constraints), each walked along the chain to its target.
#pragma once

#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::derive {

std::vector<GiNaC::symbol> joint_symbols(const model::Model& model);
// Symbols standing for the joint velocities in kernels that take them.
std::vector<GiNaC::symbol> velocity_symbols(const model::Model& model);

// A frame at most this many frames from world (world not counted) has its pose kernel written out from world;
// a deeper frame's starts from its parent's pose kernel: the deepest path of a vendored robot has 10 frames.
inline constexpr int straight_line_depth = 16;

ir::Kernel pose_kernel(const model::Model& model, int frame);      // H_world^frame
ir::Kernel position_kernel(const model::Model& model, int point);  // p_world
ir::Kernel jacobian_kernel(const model::Model& model, const model::Target& target);        // 6 × dof, world
ir::Kernel body_jacobian_kernel(const model::Model& model, int frame);                      // 6 × dof, frame coordinates
ir::Kernel jacobian_dot_qdot_kernel(const model::Model& model, const model::Target& target);  // J̇·q̇, 6 × 1
ir::Kernel pose_and_jacobian_kernel(const model::Model& model, const model::Target& target);  // H (or x) and J, shared work
ir::Kernel orientation_kernel(const model::Model& model, const model::OrientationOutput& output);  // angles, quaternion, ...
ir::Kernel constraints_kernel(const model::Model& model);           // Φ(q), m × 1
ir::Kernel constraint_jacobian_kernel(const model::Model& model);   // Φ_q, m × dof
ir::Kernel constraint_bias_kernel(const model::Model& model);       // Φ̇_q·q̇, m × 1

// Poses of all frames but world and positions of all points; then, per Jacobian target, its kernels;
// then the orientations asked for.
std::vector<ir::Kernel> all_kernels(const model::Model& model);

// The motions from the root to a frame, or on to a point.
std::vector<model::Motion> motions_to_frame(const model::Model& model, int frame);
std::vector<model::Motion> motions_to_point(const model::Model& model, int point);
std::vector<model::Motion> motions_to(const model::Model& model, const model::Target& target);
// The translations from a point's frame to the point.
std::vector<model::Motion> motions_from_frame(const model::Model& model, int point);

}  // namespace kingen::derive
