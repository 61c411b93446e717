// The C99 of closed-form IK kernels: the support every such kernel shares (<chain>_ik_flags,
// <chain>_collect_ik_solutions and helpers) and each kernel's function <chain>_ik_<frame> with its constants, computing what
// the C++ ik_<frame> computes (emit/cpp_ik) by the same operations in the same order.
#pragma once

#include "kingen/ik/lower.hpp"
#include "kingen/model/model.hpp"

#include <string>

namespace kingen::emit {

// <chain>_ik_flags, the kernels' helpers and the collection of a kernel's branches into solutions within the
// limits, for kernels of at most max_branches branches; once per header.
std::string c_ik_support(const model::Model& model, int max_branches);

// <PREFIX>_IK_<FRAME>_BRANCHES, <PREFIX>_IK_<FRAME>_MAX_SOLUTIONS and
// int <chain>_ik_<frame>(H, [free,] q, flags, capacity, p).
std::string c_ik_function(const model::Model& model, const ik::IkKernel& ik);

}  // namespace kingen::emit
