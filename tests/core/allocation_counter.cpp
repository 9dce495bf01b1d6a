#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>

namespace {
std::atomic<std::size_t> allocations{0};
}

#if defined(__GLIBC__)
// glibc lets a program replace malloc; forwarding to glibc's own implementation keeps every
// other allocation function (free, posix_memalign...) consistent with these.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* malloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}
}
namespace groovenet::testing {
bool allocations_available() { return true; }
}  // namespace groovenet::testing
#else
namespace groovenet::testing {
bool allocations_available() { return false; }
}  // namespace groovenet::testing
#endif

namespace groovenet::testing {
std::size_t allocation_count() { return allocations.load(); }
}  // namespace groovenet::testing
