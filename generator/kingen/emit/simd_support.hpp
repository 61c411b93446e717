// The C++ that a header generated with --simd carries: an inline namespace per instruction set, detail::SinCos
// (one vector sincos for all a kernel's angles) and, for chains with joints, the _batch functions' gather/scatter.
#pragma once

#include <string>

namespace kingen::emit {

// The opening and closing of the inline namespace named after the instruction set, just inside the chain's.
std::string simd_namespace_open();
std::string simd_namespace_close();

// namespace detail { ... }, placed after `dof` and Params; `batches`: with gather and scatter (dof > 0).
std::string simd_support(bool batches);

}  // namespace kingen::emit
