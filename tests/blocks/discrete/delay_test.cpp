#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;

// Driven as the simulator does at each hit: outputs, then update.
TEST(DelayBlock, OneSampleMatchesUnitDelay) {
  BlockHarness delay(make_block("delay", "{samples: 1, x0: [0.5, -2]}"), {2}, 0.1);
  BlockHarness unit(make_block("unit_delay", "{x0: [0.5, -2]}"), {2}, 0.1);
  for (int k = 0; k < 20; ++k) {
    const double t = k * 0.1;
    const std::vector<double> u{std::sin(k * 1.3), k * k - 7.0};
    delay.set_input(0, u);
    unit.set_input(0, u);
    EXPECT_EQ(delay.outputs(t), unit.outputs(t)) << "hit " << k;
    delay.update(t);
    unit.update(t);
  }
}

// u[k] = k, x0 = -1, N = 3: y = -1, -1, -1, 0, 1, 2, ... (y[k] = k - 3 from k = 3 on).
TEST(DelayBlock, ThreeSamplesByHand) {
  BlockHarness h(make_block("delay", "{samples: 3, x0: -1}"), {1}, 0.5);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  for (int k = 0; k < 12; ++k) {
    h.set_input(0, {static_cast<double>(k)});
    EXPECT_EQ(h.hit(k * 0.5)[0], k < 3 ? -1.0 : k - 3.0) << "hit " << k;
  }
}

TEST(DelayBlock, VectorInputWithPerComponentX0) {
  BlockHarness h(make_block("delay", "{samples: 2, x0: [10, 20]}"), {2}, 0.1);
  const std::vector<std::vector<double>> expected{{10, 20}, {10, 20}, {0, 0}, {1, -1}, {2, -2}, {3, -3}};
  for (int k = 0; k < 6; ++k) {
    h.set_input(0, {static_cast<double>(k), -static_cast<double>(k)});
    EXPECT_EQ(h.hit(k * 0.1), expected[static_cast<size_t>(k)]) << "hit " << k;
  }
}

TEST(DelayBlock, StateIsARingOfNSlotsAndAHead) {
  BlockHarness h(make_block("delay", "{samples: 4, x0: 7}"), {3}, 0.1);
  EXPECT_EQ(h.x().size(), 0u);
  ASSERT_EQ(h.z().size(), 4u * 3u + 1u);
  EXPECT_EQ(h.z().back(), 0);  // head
  EXPECT_EQ(h.z()[0], 7);
  EXPECT_EQ(h.z()[11], 7);
}

TEST(DelayBlock, BadParametersAreInputErrors) {
  expect_input_errors("delay", {"{samples: 0}", "{samples: 1.5}"});
  EXPECT_THROW(BlockHarness(make_block("delay", "{samples: 2, x0: [1, 2]}"), {3}, 0.1), InputError);
  EXPECT_THROW(BlockHarness(make_block("delay", "{samples: 100000000}"), {1}, 0.1), InputError);
}

}  // namespace
}  // namespace blocksim
