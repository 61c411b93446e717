// The C99 function of one kernel: `static inline void <chain>_<kernel>(const double q[dof], ..., outputs,
// const <chain>_params* p)`, each output a flat array in column-major order (H[row + 4*col]).
#pragma once

#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

// The arguments of every kernel of `kind`, unnamed when `named` is false (function pointer types).
std::vector<std::string> c_arguments(const model::Model& model, ir::KernelKind kind, bool named);

std::string c_function(const model::Model& model, const ir::Kernel& kernel);

// C has no namespaces: every name carries the chain's, ur5_pose_tool0, ur5_pose_kernels.
std::string c_name(const model::Model& model, const std::string& name);

}  // namespace kingen::emit
