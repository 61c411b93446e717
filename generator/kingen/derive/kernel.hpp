// Kernels: one straight-line program per generated function (pose, position, Jacobians, J̇·q̇).
#pragma once

#include "kingen/derive/program.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::derive {

// A matrix the kernel computes; `name` is its variable in the generated function.
struct Output {
    std::string name;
    int rows = 0, cols = 0;
    std::vector<GiNaC::ex> entries;  // row-major; each a constant or an operand
    bool per_joint = false;          // one column per joint (Jacobians): cols == dof
};

struct Kernel {
    std::string name;              // the C++ function name, e.g. pose_load
    std::string summary;           // what it computes, for the comment above it
    bool takes_velocity = false;   // a second argument qd (joint velocities)
    std::vector<Step> steps;
    std::vector<Output> outputs;   // one: returned; several: written to reference arguments in this order
    GiNaC::ex flag;                // a relational reported through `bool* singular` (orientations), or empty
};

// The symbol for the working precision of the scalar type in guarded formulas (Eigen's dummy_precision).
const GiNaC::symbol& precision();

std::vector<GiNaC::symbol> joint_symbols(const model::Model& model);
// Symbols standing for the joint velocities in kernels that take them.
std::vector<GiNaC::symbol> velocity_symbols(const model::Model& model);

Kernel pose_kernel(const model::Model& model, int frame);      // H_world^frame
Kernel position_kernel(const model::Model& model, int point);  // p_world
Kernel jacobian_kernel(const model::Model& model, const model::Target& target);        // 6 × dof, world
Kernel body_jacobian_kernel(const model::Model& model, int frame);                      // 6 × dof, frame coordinates
Kernel jacobian_dot_qdot_kernel(const model::Model& model, const model::Target& target);  // J̇·q̇, 6 × 1
Kernel pose_and_jacobian_kernel(const model::Model& model, const model::Target& target);  // H (or x) and J, shared work
Kernel orientation_kernel(const model::Model& model, const model::OrientationOutput& output);  // angles, quaternion, ...
Kernel constraints_kernel(const model::Model& model);           // Φ(q), m × 1
Kernel constraint_jacobian_kernel(const model::Model& model);   // Φ_q, m × dof
Kernel constraint_bias_kernel(const model::Model& model);       // Φ̇_q·q̇, m × 1

// Poses of all frames but world and positions of all points; then, per Jacobian target, its kernels;
// then the orientations asked for.
std::vector<Kernel> all_kernels(const model::Model& model);

// The motions from the root to a frame, or on to a point.
std::vector<model::Motion> motions_to_frame(const model::Model& model, int frame);
std::vector<model::Motion> motions_to_point(const model::Model& model, int point);
std::vector<model::Motion> motions_to(const model::Model& model, const model::Target& target);

}  // namespace kingen::derive
