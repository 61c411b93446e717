// The tables at the end of a generated header: `kernels`, a descriptor of every kernel (name, kind, target,
// output shapes), and per kernel kind a table of its functions by frame or point, for any scalar type; with
// `simd`, also a table of the kind's _batch functions.
#pragma once

#include "kingen/ir/kernel.hpp"
#include "kingen/model/model.hpp"

#include <string>
#include <vector>

namespace kingen::emit {

std::string cpp_tables(const model::Model& model, const std::vector<ir::Kernel>& kernels, bool simd);

}  // namespace kingen::emit
