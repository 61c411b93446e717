// The C++ function template of one kernel: a comment saying what it computes and what it costs, the
// signature, the steps, the outputs.
#pragma once

#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>

namespace kingen::emit {

// With `simd`, the leading sin/cos steps are one detail::SinCos over their distinct angles.
std::string cpp_function(const model::Model& model, const ir::Kernel& kernel, bool simd);

}  // namespace kingen::emit
