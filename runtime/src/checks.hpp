// Argument checks of the runtime's checked entry points (internal): each throws std::invalid_argument.
#pragma once

#include "kingen/rt/model.hpp"

#include <Eigen/Core>

namespace kingen::rt::detail {

// "<function>: frame index <frame> is outside [0, <frame count>)"; likewise for points.
void check_frame(const char* function, int frame, const Model& model);
void check_point(const char* function, int point, const Model& model);

// "<function>: <name> has <size> entries, but the model has <dof> joints".
void check_joint_vector(const char* function, const char* name, Eigen::Index size, const Model& model);

}  // namespace kingen::rt::detail
