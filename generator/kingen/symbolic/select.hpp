// select(condition, a, b): the value a where the relational `condition` holds, else b. A GiNaC function, so that
// guarded formulas stay expressions in straight-line code; the C++ print context writes it as a conditional.
#pragma once

#include <ginac/ginac.h>

namespace kingen::symbolic {

DECLARE_FUNCTION_3P(select)

}  // namespace kingen::symbolic
