#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// The hold between hits is the simulator's (it calls outputs() at hits only); at a hit the block samples.
TEST(ZeroOrderHoldBlock, SamplesItsInputAtAHit) {
  BlockHarness h(make_block("zero_order_hold", "{}"), {2}, 0.01);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  EXPECT_EQ(h.x().size() + h.z().size(), 0u);
  h.set_input(0, {1.5, -2});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1.5, -2}));
  h.set_input(0, {3, 4});
  EXPECT_EQ(h.outputs(0.01), (std::vector<double>{3, 4}));
}

TEST(ZeroOrderHoldBlock, TakesNoParameters) {
  EXPECT_THROW(make_block("zero_order_hold", "{period: 1}"), InputError);
}

}  // namespace
}  // namespace blocksim
