// One step of a straight-line program: a temporary defined from joints, parameters and earlier temporaries.
#pragma once

#include <ginac/ginac.h>

namespace kingen::ir {

struct Step {
    GiNaC::symbol lhs;
    GiNaC::ex rhs;
};

// A value that needs no temporary: a constant, a symbol, or a negated symbol.
bool is_operand(const GiNaC::ex& value);

}  // namespace kingen::ir
