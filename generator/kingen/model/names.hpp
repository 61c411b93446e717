// Which names a spec may give its chain, frames, joints, parameters and points.
#pragma once

#include <string>
#include <vector>

namespace kingen::model {

bool is_cpp_keyword(const std::string& name);
// A C++ identifier that is not a keyword and not reserved by the standard (leading underscore + capital, "__").
bool is_valid_name(const std::string& name);

// `main`, a C keyword that C++ lacks, or a name the C library defines as a macro or a global (NAN, EOF, errno, M_PI, ...):
// wrong where a name is emitted as it is, as the chain's namespace and the parameters' members are.
bool is_c_reserved(const std::string& name);

// The namespaces a generated C++ header uses, which a chain's own namespace must not be.
const std::vector<std::string>& reserved_namespaces();
bool is_reserved_namespace(const std::string& name);

}  // namespace kingen::model
