// The allocation counter itself: it is live in this program (the other tests here would pass vacuously
// otherwise).
#include <gtest/gtest.h>

#include <vector>

#include "tests/support/alloc_guard.hpp"

namespace blocksim::testing {
namespace {

TEST(AllocationCounter, CountsANew) {
#if !BLOCKSIM_ALLOCATIONS_COUNTED
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#else
  const AllocationCounter counter;
  auto* v = new std::vector<double>(100);
  EXPECT_GT(counter.count(), 0);
  delete v;
#endif
}

}  // namespace
}  // namespace blocksim::testing
