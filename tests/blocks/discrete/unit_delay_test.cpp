#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(UnitDelayBlock, FirstHitGivesX0ThenThePreviousInput) {
  BlockHarness h(make_block("unit_delay", "{x0: [1, 2]}"), {2}, 0.1);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 2}));
  h.set_input(0, {3, 4});
  h.update(0);
  EXPECT_EQ(h.outputs(0.1), (std::vector<double>{3, 4}));
}

// Driven as the simulator does at each hit (outputs, then update) with u[k] = k: y[k] = k - 1.
TEST(UnitDelayBlock, DelaysASequenceByOneSample) {
  BlockHarness h(make_block("unit_delay", "{x0: -1}"), {1}, 0.5);
  for (int k = 0; k < 10; ++k) {
    h.set_input(0, {static_cast<double>(k)});
    EXPECT_EQ(h.hit(k * 0.5)[0], k - 1.0) << "hit " << k;
  }
}

TEST(UnitDelayBlock, StateIsDiscreteAndScalarX0Broadcasts) {
  BlockHarness h(make_block("unit_delay", "{x0: 7}"), {3}, 0.1);
  EXPECT_EQ(h.x().size(), 0u);
  EXPECT_EQ(h.z(), (std::vector<double>{7, 7, 7}));
}

TEST(UnitDelayBlock, X0WidthDifferentFromTheInputIsAnInputError) {
  EXPECT_THROW(BlockHarness(make_block("unit_delay", "{x0: [1, 2]}"), {3}, 0.1), InputError);
}

}  // namespace
}  // namespace blocksim
