#pragma once
// Counts heap allocations (malloc, calloc, realloc: Eigen and operator new both end there) so a
// test can prove that a real-time call allocates nothing. Eigen's own EIGEN_RUNTIME_NO_MALLOC
// guard is an eigen_assert, which Release builds compile out, so it cannot prove it in the
// builds we ship. Counting needs glibc (allocation_counter.cpp replaces malloc there); elsewhere
// (emscripten's libc) allocations_available() is false and tests say so.
#include <cstddef>

namespace groovenet::testing {
bool allocations_available();
std::size_t allocation_count();
}  // namespace groovenet::testing
