#pragma once
// Counts heap allocations so a test can prove that a real-time call allocates nothing. Eigen's
// own EIGEN_RUNTIME_NO_MALLOC guard is an eigen_assert, which Release builds compile out, so it
// cannot prove it in the builds we ship.
//
// allocation_counter.cpp replaces the global operator new everywhere, and on glibc also malloc,
// calloc and realloc (Eigen allocates with malloc directly). Under AddressSanitizer malloc is
// left to the sanitizer and only operator new is counted; allocations_counted_fully() says
// whether malloc is covered.
#include <cstddef>

namespace groovenet::testing {
std::size_t allocation_count();
bool allocations_counted_fully();
}  // namespace groovenet::testing
