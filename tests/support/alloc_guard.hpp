#pragma once
// Heap allocations counted, in the style of Drake's LimitMalloc. tests/support/alloc_guard.cpp replaces
// malloc, calloc, realloc, aligned_alloc, posix_memalign and operator new for the whole program it is linked
// into, so it is linked into one program only (alloc_tests): every other test program keeps the real
// allocator. Eigen allocates with malloc and the engine with operator new: both are counted. Under
// AddressSanitizer, which owns malloc itself, nothing is counted: BLOCKSIM_ALLOCATIONS_COUNTED is 0 and the
// tests skip.

#if defined(__SANITIZE_ADDRESS__)
#define BLOCKSIM_ALLOCATIONS_COUNTED 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BLOCKSIM_ALLOCATIONS_COUNTED 0
#endif
#endif
#ifndef BLOCKSIM_ALLOCATIONS_COUNTED
#define BLOCKSIM_ALLOCATIONS_COUNTED 1
#endif

namespace blocksim::testing {

// Every allocation since the program started.
long allocation_count();

// Allocations made while it is alive: `AllocationCounter c; work(); EXPECT_EQ(c.count(), 0);`.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_count()) {}
  long count() const { return allocation_count() - start_; }

 private:
  long start_;
};

}  // namespace blocksim::testing
