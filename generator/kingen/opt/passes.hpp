// The optimisation pipeline that `kingen generate` runs on every kernel, in a fixed order.
#pragma once

#include "kingen/ir/kernel.hpp"

namespace kingen::opt {

// fold_constants, remove_dead_code (so that CSE counts only live uses), eliminate_common_subexpressions,
// fold_constants again, remove_dead_code, share_factors, remove_dead_code, and hoist_trig last.
ir::Kernel optimise(ir::Kernel kernel);

}  // namespace kingen::opt
