// Constant folding: steps that became a constant, a temporary or a negated temporary are substituted into their
// uses, and conditionals decided by numbers or with equal branches are resolved.
#pragma once

#include "kingen/ir/kernel.hpp"

namespace kingen::opt {

// GiNaC already folds exact 0 and ±1 in sums, products and powers as expressions are built; what can survive
// into a program is a step whose value is an operand (after other passes), a select whose condition compares
// two numbers, and a select whose branches are equal. Outputs stay operands.
ir::Kernel fold_constants(ir::Kernel kernel);

}  // namespace kingen::opt
