#pragma once
// Counts heap allocations between start() and stop(), for the "no allocation
// per solve" tests. Include in exactly one translation unit of a test binary.
// glibc builds interpose malloc & co.; under AddressSanitizer, which owns
// malloc, the sanitizer's allocation hook counts instead (an interposed malloc
// there aborts ASan's start-up).
#include <cstddef>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TERRACE_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define TERRACE_TEST_ASAN 1
#endif

namespace allocation_counter {
inline volatile bool counting = false;
inline volatile long allocations = 0;
inline void start() {
  allocations = 0;
  counting = true;
}
inline long stop() {
  counting = false;
  return allocations;
}
inline void count() {
  if (counting) allocations = allocations + 1;
}
}  // namespace allocation_counter

#ifdef TERRACE_TEST_ASAN
#include <sanitizer/allocator_interface.h>
// The sanitizer calls this (weak in its runtime) on every allocation.
extern "C" void __sanitizer_malloc_hook(const volatile void*, std::size_t) { allocation_counter::count(); }
#else
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_memalign(std::size_t, std::size_t);
extern "C" void* malloc(std::size_t n) {
  allocation_counter::count();
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  allocation_counter::count();
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  allocation_counter::count();
  return __libc_realloc(p, n);
}
extern "C" void* memalign(std::size_t a, std::size_t n) {
  allocation_counter::count();
  return __libc_memalign(a, n);
}
extern "C" int posix_memalign(void** out, std::size_t a, std::size_t n) {
  allocation_counter::count();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;
}
extern "C" void* aligned_alloc(std::size_t a, std::size_t n) {
  allocation_counter::count();
  return __libc_memalign(a, n);
}
#endif
