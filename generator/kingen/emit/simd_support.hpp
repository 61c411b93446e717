// The C++ that a header generated with --simd carries: detail::SinCos (one vector sincos for all a kernel's
// angles) and, for chains with joints, the gather and scatter of the _batch functions.
#pragma once

#include <string>

namespace kingen::emit {

// namespace detail { ... }, placed after `dof` and Params; `batches`: with gather and scatter (dof > 0).
std::string simd_support(bool batches);

}  // namespace kingen::emit
