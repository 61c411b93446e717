// Common-subexpression elimination across all steps of one kernel, beyond the Program's sharing of identical
// right-hand sides: a repeated sum, product, power or call inside right-hand sides becomes one temporary.
#pragma once

#include "kingen/ir/kernel.hpp"

namespace kingen::opt {

// A sum, product, power or function call that occurs in two places (two right-hand sides, or twice in one)
// is computed once, in a temporary u<N> defined just before its first use; an expression equal to an earlier
// step's whole right-hand side becomes that step's temporary. Radicands of several half-integer powers get one
// sqrt: x^(-1/2) and x^(3/2) become 1/r and r^3 with r = sqrt(x). Arguments of sin/cos steps are left alone
// (the compiler shares them) and relationals never become temporaries. Deterministic: candidates are found
// in program order, never in GiNaC's hash order.
ir::Kernel eliminate_common_subexpressions(ir::Kernel kernel);

}  // namespace kingen::opt
