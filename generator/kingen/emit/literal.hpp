// Constants of the spec as C and C++ literals: a value (a parameter, a limit) as a double, 12.0 rather than 12 (an
// int), and a name as a string.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace kingen::emit {

// `value` must evaluate to a real number.
std::string double_literal(const GiNaC::ex& value);

// `text` as a C and C++ string literal: quotes, backslashes, question marks and every byte outside printable ASCII escaped (octal,
// which unlike \x cannot run into the next character), so that no name from a robot file becomes code.
std::string string_literal(const std::string& text);

}  // namespace kingen::emit
