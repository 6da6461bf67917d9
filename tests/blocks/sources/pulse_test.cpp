#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::expect_output_at;
using testing::make_block;

// amplitude 2, period 1, high for 0.25 s of each period, first rise at 0.5 s.
const char* kPulse = "{amplitude: 2, period: 1, duty: 0.25, delay: 0.5}";

TEST(PulseBlock, HighForDutyTimesPeriodAfterEachRise) {
  BlockHarness h(make_block("pulse", kPulse), {});
  expect_output_at(
      h, {{0.0, 0}, {0.49, 0}, {0.5, 2}, {0.74, 2}, {0.75, 0}, {1.49, 0}, {1.5, 2}, {101.6, 2}, {101.8, 0}});
}

TEST(PulseBlock, EdgesAreBreakpoints) {
  BlockHarness h(make_block("pulse", kPulse), {});
  EXPECT_EQ(h.breakpoints(2.0), (std::vector<double>{0.5, 0.75, 1.5, 1.75}));
  EXPECT_EQ(h.breakpoints(1.6), (std::vector<double>{0.5, 0.75, 1.5}));
}

TEST(PulseBlock, ReadsMajorStepTimeSoEdgesAreNotSmeared) {
  BlockHarness h(make_block("pulse", kPulse), {});
  EXPECT_EQ(h.outputs(0.75, /*t_major=*/0.7)[0], 2);  // last stage of the step ending on the falling edge
  EXPECT_EQ(h.outputs(0.5, /*t_major=*/0.45)[0], 0);  // last stage of the step ending on the rising edge
  EXPECT_EQ(h.outputs(0.8, /*t_major=*/0.75)[0], 0);
}

// With periods that are not exact in binary, landing exactly on a breakpoint must give the new level and
// the double just before it the old one, at every edge: breakpoints and levels agree bit for bit.
TEST(PulseBlock, EveryBreakpointSwitchesTheLevelExactlyThere) {
  BlockHarness h(make_block("pulse", "{period: 0.1, duty: 0.3, delay: 0.03}"), {});
  const auto edges = h.breakpoints(20.0);
  ASSERT_EQ(edges.size(), 400u);  // 200 periods in [0.03, 20]
  for (size_t i = 0; i < edges.size(); ++i) {
    const bool rising = i % 2 == 0;
    const double before = std::nextafter(edges[i], -std::numeric_limits<double>::infinity());
    EXPECT_EQ(h.outputs(edges[i])[0], rising ? 1 : 0) << "edge " << i << " at " << edges[i];
    EXPECT_EQ(h.outputs(before)[0], rising ? 0 : 1) << "just before edge " << i;
  }
}

TEST(PulseBlock, DutyZeroIsNeverHighAndDutyOneIsHighAfterDelay) {
  BlockHarness off(make_block("pulse", "{duty: 0}"), {});
  EXPECT_EQ(off.outputs(0.0)[0], 0);
  EXPECT_EQ(off.outputs(0.3)[0], 0);
  EXPECT_TRUE(off.breakpoints(10).empty());
  BlockHarness on(make_block("pulse", "{duty: 1, delay: 2}"), {});
  expect_output_at(on, {{1.9, 0}, {2.0, 1}, {7.99, 1}});
  EXPECT_EQ(on.breakpoints(10), (std::vector<double>{2}));
}

TEST(PulseBlock, VectorAmplitude) {
  BlockHarness h(make_block("pulse", "{amplitude: [1, -3]}"), {});
  EXPECT_EQ(h.outputs(0.1), (std::vector<double>{1, -3}));
  EXPECT_EQ(h.outputs(0.6), (std::vector<double>{0, 0}));
}

TEST(PulseBlock, BadParametersAreInputErrors) {
  expect_input_errors("pulse", {"{period: 0}", "{period: -1}", "{duty: 1.5}", "{delay: -1}"});
}

TEST(PulseBlock, AbsurdlyManyEdgesAreAnInputError) {
  BlockHarness h(make_block("pulse", "{period: 1.0e-9}"), {});
  EXPECT_THROW(h.breakpoints(100), InputError);
}

}  // namespace
}  // namespace blocksim
