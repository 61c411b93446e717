// A constant as a double literal that reads as one in C and C++: 12.0, not 12 (which would be an int).
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::emit {

// `value` must evaluate to a real number.
std::string double_literal(const GiNaC::ex& value);

}  // namespace kingen::emit
