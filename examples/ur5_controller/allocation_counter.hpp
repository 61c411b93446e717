// Counts the program's heap allocations, to show that the control loop makes none.
#pragma once

#include <cstddef>

namespace example {

// Calls so far of global operator new (every form) and of malloc, calloc and realloc from objects linked
// with --wrap=malloc,--wrap=calloc,--wrap=realloc (Eigen allocates through std::malloc).
std::size_t allocations() noexcept;

}  // namespace example
