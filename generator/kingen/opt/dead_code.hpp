// Dead-code removal: drops every step of a kernel that no output depends on.
#pragma once

#include "kingen/ir/kernel.hpp"

namespace kingen::opt {

ir::Kernel remove_dead_code(ir::Kernel kernel);

}  // namespace kingen::opt
