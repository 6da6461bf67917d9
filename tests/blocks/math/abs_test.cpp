#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(AbsBlock, AbsoluteValueOfEachComponent) {
  BlockHarness h(make_block("abs", "{}"), {4});
  ASSERT_EQ(h.output_width(0), 4);
  h.set_input(0, {-2, 0, 3.5, -0.25});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{2, 0, 3.5, 0.25}));
}

// Mode: +1 where u >= 0 at the last major step, -1 below; the surface is u.
TEST(AbsBlock, ModesAndSurfaces) {
  BlockHarness h(make_block("abs", "{}"), {3});
  ASSERT_EQ(h.block().num_modes(), 3);
  ASSERT_EQ(h.block().crossing_directions(), std::vector<Crossing>(3, Crossing::Either));
  h.set_input(0, {-2, 0, 3});
  h.outputs(0);
  EXPECT_EQ(h.modes(), (std::vector<double>{-1, 1, 1}));
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{-2, 0, 3}));
}

// Fixed-step solvers: |u| at every evaluation, whatever the mode.
TEST(AbsBlock, FixedStepStagesTakeTheAbsoluteValue) {
  BlockHarness h(make_block("abs", "{}"), {2});
  h.set_input(0, {-1, 1});
  h.outputs(0);
  h.set_input(0, {0.5, -0.25});
  EXPECT_EQ(h.outputs(0.1, 0, false), (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(h.modes(), (std::vector<double>{-1, 1}));  // held: only a major step decides
}

// A solver that locates the corner: stages compute mode * u, so past the corner y goes on linearly (below
// zero) until the solver lands there; the major step then flips the mode.
TEST(AbsBlock, LocatingSolverStagesHoldTheMode) {
  BlockHarness h(make_block("abs", "{}"), {2});
  h.set_locates_events(true);
  h.set_input(0, {-1, 1});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 1}));
  h.set_input(0, {0.5, -0.25});
  EXPECT_EQ(h.outputs(0.1, 0, false), (std::vector<double>{-0.5, -0.25}));
  EXPECT_EQ(h.event(0.1, {1, -1}), false);
  EXPECT_EQ(h.output(), (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(h.modes(), (std::vector<double>{1, -1}));
}

// Partials: the held sign under a solver that locates the corner (y = mode * u inside a step, even past the
// corner), the sign of u under a fixed-step one.
TEST(AbsBlock, PartialsAreTheSign) {
  BlockHarness h(make_block("abs", "{}"), {2});
  h.set_locates_events(true);
  h.set_input(0, {0.5, 2});
  h.modes() = {-1, 1};
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)), Eigen::Vector2d(-1, 1).asDiagonal().toDenseMatrix());
  testing::expect_partials_match_central_differences(h);
  BlockHarness fixed(make_block("abs", "{}"), {2});
  fixed.set_input(0, {-0.5, 2});
  EXPECT_EQ(Eigen::MatrixXd(fixed.partials(0).dy_du(0, 0)),
            Eigen::Vector2d(-1, 1).asDiagonal().toDenseMatrix());
  testing::expect_partials_match_central_differences(fixed);
}

}  // namespace
}  // namespace blocksim
