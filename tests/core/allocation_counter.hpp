#pragma once
// Counts calls of the global operator new in this test binary (allocation_counter.cpp replaces
// it), so a test can prove that a per-block call allocates nothing.
#include <cstddef>

namespace groovenet::testing {
std::size_t allocations();
}
