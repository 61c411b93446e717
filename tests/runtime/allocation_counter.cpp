// Replaces global operator new and wraps malloc to count allocations (see allocation_counter.hpp).
// In its own translation unit so that no caller sees these definitions inline.
#include "allocation_counter.hpp"

#include <cstdlib>
#include <new>

extern "C" void* __real_malloc(std::size_t size);

namespace {

std::size_t count = 0;  // the tests are single-threaded

void* counted_malloc(std::size_t size) noexcept {
    ++count;
    return __real_malloc(size == 0 ? 1 : size);
}

}  // namespace

// --wrap=malloc sends the test and runtime objects' malloc calls here.
extern "C" void* __wrap_malloc(std::size_t size) { return counted_malloc(size); }

// The whole non-aligned family, so that no form falls back to another allocator (sanitizers
// intercept the forms they are not given) and every allocation pairs with its deallocation.
void* operator new(std::size_t size) {
    if (void* p = counted_malloc(size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

std::size_t kingen::rt::test::allocations() { return count; }
