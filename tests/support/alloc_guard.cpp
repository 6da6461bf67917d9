// The counting allocator behind tests/support/alloc_guard.hpp: glibc's __libc_* functions do the work.
#include "tests/support/alloc_guard.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

namespace blocksim::testing {
long allocation_count() {
  return g_allocations.load();
}
}  // namespace blocksim::testing

#if BLOCKSIM_ALLOCATIONS_COUNTED
extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void* __libc_memalign(size_t, size_t);
extern "C" void* malloc(size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t a, size_t b) {
  ++g_allocations;
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
extern "C" void* aligned_alloc(size_t al, size_t n) {
  ++g_allocations;
  return __libc_memalign(al, n);
}
extern "C" int posix_memalign(void** out, size_t al, size_t n) {
  ++g_allocations;
  *out = __libc_memalign(al, n);
  return *out ? 0 : 12;
}
void* operator new(size_t n) {
  void* p = malloc(n);  // counted there
  if (!p) throw std::bad_alloc();
  return p;
}
void* operator new[](size_t n) {
  void* p = malloc(n);
  if (!p) throw std::bad_alloc();
  return p;
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, size_t) noexcept {
  std::free(p);
}
#endif
