#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_output_at;
using testing::make_block;

// Knots (0, 0), (1, 2), (3, -2).
const char* kLinear = "{times: [0, 1, 3], values: [0, 2, -2]}";
const char* kHold = "{times: [0, 1, 3], values: [0, 2, -2], interpolation: hold}";

TEST(PiecewiseBlock, LinearInterpolationByHand) {
  BlockHarness h(make_block("piecewise", kLinear), {});
  EXPECT_EQ(h.output_width(0), 1);
  expect_output_at(h, {{0.0, 0}, {0.5, 1}, {1.0, 2}, {1.5, 1}, {2.0, 0}, {3.0, -2}});
  EXPECT_EQ(h.outputs(10.0)[0], -2);  // after the last time the last value holds
}

TEST(PiecewiseBlock, FirstValueHoldsBeforeTheFirstTime) {
  BlockHarness h(make_block("piecewise", "{times: [1, 2], values: [5, 7]}"), {});
  expect_output_at(h, {{0.0, 5}, {0.75, 5}, {1.5, 6}, {3.0, 7}});
}

TEST(PiecewiseBlock, HoldIsTheValueOfTheLastTimeNotAfterT) {
  BlockHarness h(make_block("piecewise", kHold), {});
  expect_output_at(h, {{0.0, 0}, {0.99, 0}, {1.0, 2}, {2.9, 2}, {3.0, -2}, {50.0, -2}});
}

TEST(PiecewiseBlock, HoldReadsMajorStepTimeSoEdgesAreNotSmeared) {
  BlockHarness h(make_block("piecewise", kHold), {});
  EXPECT_EQ(h.outputs(1.0, /*t_major=*/0.9)[0], 0);  // last stage of the step ending on the edge
  EXPECT_EQ(h.outputs(1.1, /*t_major=*/1.0)[0], 2);
}

TEST(PiecewiseBlock, EveryTimeAfterZeroIsABreakpoint) {
  BlockHarness hold(make_block("piecewise", kHold), {});
  EXPECT_EQ(hold.breakpoints(5.0), (std::vector<double>{1, 3}));
  EXPECT_EQ(hold.breakpoints(2.0), (std::vector<double>{1}));
  BlockHarness linear(make_block("piecewise", "{times: [0.5, 1], values: [0, 1]}"), {});
  EXPECT_EQ(linear.breakpoints(5.0), (std::vector<double>{0.5, 1}));  // kinks of a linear profile too
}

TEST(PiecewiseBlock, VectorRowsDriveSeveralOutputs) {
  BlockHarness h(make_block("piecewise", "{times: [0, 1, 2], values: [[0, 10], [1, 20], [1, 0]]}"), {});
  EXPECT_EQ(h.output_width(0), 2);
  EXPECT_EQ(h.outputs(0.5), (std::vector<double>{0.5, 15}));
  EXPECT_EQ(h.outputs(1.5), (std::vector<double>{1, 10}));
  EXPECT_EQ(h.outputs(4.0), (std::vector<double>{1, 0}));
  BlockHarness one(make_block("piecewise", "{times: [0], values: [[1, 2, 3]]}"), {});
  EXPECT_EQ(one.outputs(7.0), (std::vector<double>{1, 2, 3}));
}

// A sawtooth: 0 -> 4 over [0, 2), repeated with period 2.
TEST(PiecewiseBlock, RepeatedLinearProfileIsPeriodic) {
  BlockHarness h(make_block("piecewise", "{times: [0, 2], values: [0, 4], repeat: true}"), {});
  EXPECT_EQ(h.outputs(1.0)[0], 2);
  EXPECT_EQ(h.outputs(2.0)[0], 0);  // a new period
  EXPECT_EQ(h.outputs(3.0)[0], 2);
  EXPECT_EQ(h.outputs(5.5)[0], 3);
  EXPECT_EQ(h.outputs(2.0, /*t_major=*/1.5)[0], 4);  // the step ending on the wrap stays on its ramp
  EXPECT_EQ(h.breakpoints(5.0), (std::vector<double>{2, 4}));
}

// Period 2; within each period: first value before 0.5, then 1 on [0.5, 1), 2 on [1, 2). The last row only
// marks the end of the period.
TEST(PiecewiseBlock, RepeatedHoldProfile) {
  BlockHarness h(
      make_block("piecewise", "{times: [0.5, 1, 2], values: [1, 2, 3], interpolation: hold, repeat: true}"),
      {});
  expect_output_at(h, {{0.2, 1}, {0.5, 1}, {1.0, 2}, {1.99, 2}, {2.0, 1}, {3.0, 2}, {201.5, 2}});
  EXPECT_EQ(h.breakpoints(4.5), (std::vector<double>{0.5, 1, 2, 2.5, 3, 4, 4.5}));
}

// With times that are not exact in binary, landing exactly on a breakpoint must give the new row and the
// double just before it the old one, at every edge of every period: breakpoints and rows agree bit for bit.
TEST(PiecewiseBlock, EveryBreakpointSwitchesTheRowExactlyThere) {
  BlockHarness h(make_block("piecewise",
                            "{times: [0, 0.03, 0.1], values: [1, 2, 99], interpolation: hold, repeat: true}"),
                 {});
  const auto edges = h.breakpoints(20.0);
  ASSERT_EQ(edges.size(), 400u);  // 0.03 + 0.1 k and 0.1 (k + 1) for k = 0..199
  for (size_t i = 0; i < edges.size(); ++i) {
    const bool up = i % 2 == 0;  // to row 2 at 0.03 into a period, back to row 1 at its end
    const double before = std::nextafter(edges[i], -std::numeric_limits<double>::infinity());
    EXPECT_EQ(h.outputs(edges[i])[0], up ? 2 : 1) << "edge " << i << " at " << edges[i];
    EXPECT_EQ(h.outputs(before)[0], up ? 1 : 2) << "just before edge " << i;
  }
}

TEST(PiecewiseBlock, BadTablesAreInputErrors) {
  EXPECT_THROW(make_block("piecewise", "{times: [0, 1]}"), InputError);  // no values
  EXPECT_THROW(make_block("piecewise", "{times: [0, 1, 1], values: [0, 1, 2]}"),
               InputError);                                                                 // not increasing
  EXPECT_THROW(make_block("piecewise", "{times: [-1, 1], values: [0, 1]}"), InputError);    // before 0
  EXPECT_THROW(make_block("piecewise", "{times: [0, 1], values: [0, 1, 2]}"), InputError);  // rows != times
  EXPECT_THROW(make_block("piecewise", "{times: [0], values: [1, 2]}"), InputError);        // [[1, 2]] meant
  EXPECT_THROW(make_block("piecewise", "{times: [0, 1], values: [0, 1], interpolation: cubic}"), InputError);
  EXPECT_THROW(make_block("piecewise", "{times: [0], values: [1], repeat: true}"), InputError);  // period 0
  EXPECT_THROW(BlockHarness(make_block("piecewise", "{times: [0, 1e-9], values: [0, 1], repeat: true}"), {})
                   .breakpoints(100.0),
               InputError);  // 1e11 knots
}

}  // namespace
}  // namespace blocksim
