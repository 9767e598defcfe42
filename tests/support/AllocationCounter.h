// Counts every global operator new of a test binary, for the tests that hold
// the per-frame paths (tracker update, teleoperation loop, painting) to no
// allocation. Include in exactly one source file of the binary.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace trigrasp::test {
inline std::atomic<long> allocations{0};
}  // namespace trigrasp::test

void* operator new(std::size_t n) {
    ++trigrasp::test::allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
