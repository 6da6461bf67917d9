#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"
#include "tests/support/error_text.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

constexpr const char* kRelay = "{on_point: 0.5, off_point: -0.5, on_value: 2, off_value: -1}";

TEST(RelayBlock, StartsOnOnlyAtOrAboveTheOnPoint) {
  BlockHarness h(make_block("relay", kRelay), {3});
  h.set_input(0, {0.5, 0.4, -2});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{2, -1, -1}));
  EXPECT_EQ(h.modes(), (std::vector<double>{1, 0, 0}));
}

// Switches on at u >= 0.5, off at u <= -0.5, holds in between.
TEST(RelayBlock, Hysteresis) {
  BlockHarness h(make_block("relay", kRelay), {1});
  const std::pair<double, double> u_y[] = {{0, -1},    {0.49, -1}, {0.5, 2}, {0, 2},  {-0.49, 2},
                                           {-0.5, -1}, {0, -1},    {0.7, 2}, {-3, -1}};
  double t = 0;
  for (const auto& [u, y] : u_y) {
    h.set_input(0, {u});
    EXPECT_EQ(h.outputs(t)[0], y) << "u = " << u;
    t += 0.1;
  }
}

// Between major steps the state is held whatever u does: y is constant inside a solver step.
TEST(RelayBlock, SolverStagesHoldTheState) {
  BlockHarness h(make_block("relay", kRelay), {1});
  h.set_input(0, {1});
  h.outputs(0);
  h.set_input(0, {-5});
  EXPECT_EQ(h.outputs(0.05, 0, false)[0], 2);
  EXPECT_EQ(h.modes()[0], 1);
  EXPECT_EQ(h.outputs(0.1)[0], -1);
}

// The surface follows the state: u - on_point while off, u - off_point while on.
TEST(RelayBlock, SurfaceWatchesTheNextSwitchingPoint) {
  BlockHarness h(make_block("relay", kRelay), {1});
  EXPECT_EQ(h.block().crossing_directions(), std::vector<Crossing>{Crossing::Either});
  h.set_input(0, {0});
  h.outputs(0);
  EXPECT_EQ(h.zero_crossings(0)[0], -0.5);
  h.set_input(0, {1});
  h.outputs(0.1);
  EXPECT_EQ(h.zero_crossings(0.1)[0], 1.5);
  h.set_input(0, {-0.25});
  EXPECT_EQ(h.zero_crossings(0.2)[0], 0.25);  // still on: its off point is ahead
}

// A located crossing switches even when the time found is a rounding short of the point, and the major
// step that follows keeps the new state (u is between the points); a direction the state cannot cross in
// changes nothing.
TEST(RelayBlock, EventSwitchesInTheDirectionCrossed) {
  BlockHarness h(make_block("relay", kRelay), {2});
  h.set_input(0, {0, 0});
  h.outputs(0);
  h.set_input(0, {0.5 - 1e-12, 0.3});
  EXPECT_FALSE(h.event(0.1, {1, -1}));
  EXPECT_EQ(h.modes(), (std::vector<double>{1, 0}));
  EXPECT_EQ(h.output(), (std::vector<double>{2, -1}));
  h.set_input(0, {-0.5 + 1e-12, 0.3});
  h.event(0.2, {-1, 0});
  EXPECT_EQ(h.output(), (std::vector<double>{-1, -1}));
}

TEST(RelayBlock, EqualPointsMakeAThresholdSwitchOnAtThePoint) {
  BlockHarness h(make_block("relay", "{on_point: 1, off_point: 1}"), {1});
  h.set_input(0, {1});
  EXPECT_EQ(h.outputs(0)[0], 1);
  h.set_input(0, {0.999});
  EXPECT_EQ(h.outputs(0.1)[0], 0);
}

TEST(RelayBlock, PerComponentParameters) {
  BlockHarness h(
      make_block("relay", "{on_point: [1, 2], off_point: [0, 1], on_value: [10, 20], off_value: 0}"), {2});
  h.set_input(0, {1.5, 1.5});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{10, 0}));
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{1.5, -0.5}));
}

TEST(RelayBlock, RefusesAnOffPointAboveTheOnPoint) {
  EXPECT_TRUE(testing::refused_with("relay", "{on_point: 0, off_point: 1}", {1}, "off_point"));
  EXPECT_TRUE(testing::refused_with("relay", "{on_point: [1, 2], off_point: [0, 3]}", {2}, "above on_point"));
  EXPECT_TRUE(testing::refused_with("relay", "{on_value: [1, 2, 3]}", {2}, "on_value"));
  const std::string text =
      testing::error_text([] { BlockHarness h(make_block("relay", "{on_point: 0, off_point: 1}"), {1}); });
  EXPECT_EQ(text.rfind("<params of blk>:1:26: error: block 'blk', parameter 'off_point'", 0), 0u) << text;
}

// Partials: none; the output is the held state's value, whatever u does inside a step.
TEST(RelayBlock, PartialsAreZero) {
  BlockHarness h(make_block("relay", kRelay), {2});
  h.set_input(0, {1, -1});
  h.outputs(0);
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0.1).dy_du(0, 0)), Eigen::MatrixXd::Zero(2, 2));
  testing::expect_partials_match_central_differences(h, 0.1);
}

}  // namespace
}  // namespace blocksim
