// Evaluates a kernel's straight-line program numerically, step by step: for checks inside the generator
// (mobility in `kingen check`), not for speed.
#pragma once

#include "kingen/ir/kernel.hpp"

#include <vector>

namespace kingen::derive {

// The kernel's outputs, row-major and concatenated, with `inputs` giving a number for every joint and parameter.
std::vector<double> evaluate(const ir::Kernel& kernel, const GiNaC::exmap& inputs);

}  // namespace kingen::derive
