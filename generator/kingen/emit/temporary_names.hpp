// Readable names for a kernel's temporaries in generated code: the lecture's c_q234 and s_q1 for the cosine
// and sine of joint angles (as `kingen print --abbrev` writes them; c_angle1 where an angle has no such name),
// t1, t2, ... for the rest, numbered densely
// in the order they are defined. Names change only the text: the order of operands stays that of the IR.
#pragma once

#include "kingen/emit/print_contexts.hpp"
#include "kingen/ir/kernel.hpp"

namespace kingen::emit {

using SymbolNames = print_cpp::Names;

SymbolNames temporary_names(const ir::Kernel& kernel);

}  // namespace kingen::emit
