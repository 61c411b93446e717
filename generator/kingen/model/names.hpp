// Which names a spec may give its chain, frames, joints, parameters and points.
#pragma once

#include <string>

namespace kingen::model {

bool is_cpp_keyword(const std::string& name);
// A C++ identifier that is not a keyword and not reserved by the standard (leading underscore + capital, "__").
bool is_valid_name(const std::string& name);

}  // namespace kingen::model
