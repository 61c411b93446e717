// Dead-code removal: drops every step of a kernel that no output depends on.
#pragma once

#include "kingen/derive/kernel.hpp"

namespace kingen::opt {

derive::Kernel remove_dead_code(derive::Kernel kernel);

}  // namespace kingen::opt
