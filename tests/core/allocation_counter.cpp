#include "allocation_counter.hpp"
#include "address_sanitizer.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> allocations{0};
}

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

// AddressSanitizer brings its own malloc, which must stay.
#if defined(__GLIBC__) && !defined(GROOVENET_UNDER_ASAN)
#define GROOVENET_COUNT_MALLOC 1
// glibc lets a program replace malloc; forwarding to glibc's own implementation keeps every
// other allocation function (free, posix_memalign...) consistent with these. (operator new
// above then counts twice, which is harmless: the tests only ask for zero.)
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
#endif

namespace groovenet::testing {
std::size_t allocation_count() { return allocations.load(); }
#ifdef GROOVENET_COUNT_MALLOC
bool allocations_counted_fully() { return true; }
#else
bool allocations_counted_fully() { return false; }
#endif
}  // namespace groovenet::testing
