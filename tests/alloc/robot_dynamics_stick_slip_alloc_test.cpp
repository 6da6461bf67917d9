// No heap allocation in the plant's per-stage calls under a solver that locates events, with joints stuck
// (the held dynamics: inertia, bias terms and the free joints' Cholesky) and with none stuck (the generated
// forward dynamics with the slip modes' Coulomb terms).
#include <gtest/gtest.h>

#include <string>

#include "tests/support/alloc_guard.hpp"
#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

TEST(Allocation, PlantStickSlipDerivativesDoNotAllocate) {
#if !BLOCKSIM_ALLOCATIONS_COUNTED
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#else
  const std::string puma = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";
  testing::BlockHarness h(testing::make_block("robot_dynamics", "{model: '" + puma + "', joints: 3}"),
                          {3, 3});
  h.set_locates_events(true);
  h.set_input(0, {1.0, -2.0, 0.5});
  h.set_input(1, {0.0, 0.0, 0.0});
  for (int i = 0; i < 3; ++i) h.x()[i] = 0.2 * i - 0.1, h.x()[3 + i] = i == 1 ? 0.0 : 0.3;
  for (const std::vector<double>& modes :
       {std::vector<double>{1, 2, 1}, std::vector<double>{2, 2, 2}, std::vector<double>{1, -1, 1}}) {
    h.modes() = modes;
    double sink = h.derivatives(0)[4];  // the first call may settle anything lazy
    const testing::AllocationCounter counter;
    for (int k = 0; k < 100; ++k) {
      h.outputs(0, -1, false);
      sink += h.derivatives(0)[4];
    }
    EXPECT_EQ(counter.count(), 0) << "modes " << modes[0] << " " << modes[1] << " " << modes[2];
    EXPECT_TRUE(sink == sink);
  }
#endif
}

}  // namespace
}  // namespace blocksim
