// Counts the process's heap allocations, for tests that evaluation into a reused Data allocates nothing.
#pragma once

#include <cstddef>

namespace kingen::rt::test {

// Calls of operator new (std containers) plus malloc (Eigen) so far. malloc is counted only when
// called from objects linked with --wrap=malloc (the test and runtime objects of runtime_tests);
// over-aligned operator new is not counted.
std::size_t allocations();

}  // namespace kingen::rt::test
