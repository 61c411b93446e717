// What a generated header says about closed loops: the constraint count, the independent and dependent
// joints, and, for a square partition, the velocity-level reduced kinematics composed from the loop kernels.
#pragma once

#include "kingen/model/model.hpp"

#include <string>

namespace kingen::emit {

// Whether `independent:` leaves as many dependent joints as there are constraints (Phi_dep is m × m).
bool square_partition(const model::Model& model);

std::string cpp_loop_declarations(const model::Model& model);

// joint_map, dependent_velocities and independent_jacobian_<T> (square partitions only).
std::string cpp_loop_projections(const model::Model& model);

}  // namespace kingen::emit
