// A constant of the spec (a parameter's value, a limit) as a double literal: 12.0, not 12 (which would be an int).
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::emit {

// `value` must evaluate to a real number.
std::string double_literal(const GiNaC::ex& value);

}  // namespace kingen::emit
