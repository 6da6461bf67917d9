#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(SaturationBlock, ClampsEachComponent) {
  BlockHarness h(make_block("saturation", "{lower: -1, upper: 2}"), {3});
  h.set_input(0, {-3, 0.5, 5});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{-1, 0.5, 2}));
}

TEST(SaturationBlock, PerComponentLimits) {
  BlockHarness h(make_block("saturation", "{lower: [0, -1], upper: [1, 1]}"), {2});
  h.set_input(0, {-0.5, -0.5});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0, -0.5}));
}

TEST(SaturationBlock, AMissingLimitIsNoLimit) {
  BlockHarness h(make_block("saturation", "{upper: 1}"), {2});
  h.set_input(0, {-1e300, 3});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{-1e300, 1}));
}

TEST(SaturationBlock, BadLimitsAreInputErrors) {
  EXPECT_THROW(make_block("saturation", "{}"), InputError);
  EXPECT_THROW(BlockHarness(make_block("saturation", "{lower: 2, upper: 1}"), {1}), InputError);
  EXPECT_THROW(BlockHarness(make_block("saturation", "{lower: [0, 0, 0], upper: 1}"), {2}), InputError);
}

// Modes per component: -1 below lower, 0 between, +1 above upper. Surfaces g[2i] = u - lower and
// g[2i+1] = u - upper; an absent limit's surface is the constant 1.
TEST(SaturationBlock, ModesAndSurfaces) {
  BlockHarness h(make_block("saturation", "{lower: [-1, 0, -1], upper: [2, 1, 1]}"), {3});
  ASSERT_EQ(h.block().num_modes(), 3);
  ASSERT_EQ(h.block().num_zero_crossings(), 6);
  h.set_input(0, {-3, 0.5, 1.5});
  h.outputs(0);
  EXPECT_EQ(h.modes(), (std::vector<double>{-1, 0, 1}));
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{-2, -5, 0.5, -0.5, 2.5, 0.5}));
  BlockHarness one_sided(make_block("saturation", "{upper: 1}"), {1});
  one_sided.set_input(0, {3});
  EXPECT_EQ(one_sided.zero_crossings(0), (std::vector<double>{1, 2}));
}

// Fixed-step solvers clamp at every stage, whatever the mode.
TEST(SaturationBlock, FixedStepStagesClamp) {
  BlockHarness h(make_block("saturation", "{lower: -1, upper: 1}"), {2});
  h.set_input(0, {0, 5});
  h.outputs(0);
  h.set_input(0, {3, 0.25});
  EXPECT_EQ(h.outputs(0.1, 0, false), (std::vector<double>{1, 0.25}));
  EXPECT_EQ(h.modes(), (std::vector<double>{0, 1}));
}

// A solver that locates the corners: stages hold the mode (u, or the limit), so y is smooth inside the
// step; the event's major step takes the new piece.
TEST(SaturationBlock, LocatingSolverStagesHoldTheMode) {
  BlockHarness h(make_block("saturation", "{lower: -1, upper: 1}"), {2});
  h.set_locates_events(true);
  h.set_input(0, {0, 5});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0, 1}));
  h.set_input(0, {3, 0.25});
  EXPECT_EQ(h.outputs(0.1, 0, false), (std::vector<double>{3, 1}));
  EXPECT_EQ(h.event(0.1, {0, 1, 0, -1}), false);
  EXPECT_EQ(h.output(), (std::vector<double>{1, 0.25}));
  EXPECT_EQ(h.modes(), (std::vector<double>{1, 0}));
}

// Partials: 1 inside the band, 0 at a limit. Under a solver that locates the corners from the held mode (here
// the first component is held at its upper limit although u is back inside: the slope is still 0); under a
// fixed-step one from where u is.
TEST(SaturationBlock, PartialsFollowTheMode) {
  BlockHarness h(make_block("saturation", "{lower: -1, upper: 1}"), {3});
  h.set_locates_events(true);
  h.set_input(0, {0.5, 2, -3});
  h.modes() = {1, 1, -1};
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)),
            Eigen::Vector3d(0, 0, 0).asDiagonal().toDenseMatrix());
  h.modes() = {0, 1, -1};
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)),
            Eigen::Vector3d(1, 0, 0).asDiagonal().toDenseMatrix());
  testing::expect_partials_match_central_differences(h);  // held modes: the output is smooth
  BlockHarness fixed(make_block("saturation", "{lower: -1, upper: 1}"), {3});
  fixed.set_input(0, {0.5, 2, -3});
  EXPECT_EQ(Eigen::MatrixXd(fixed.partials(0).dy_du(0, 0)),
            Eigen::Vector3d(1, 0, 0).asDiagonal().toDenseMatrix());
  testing::expect_partials_match_central_differences(fixed);  // away from the corners
}

}  // namespace
}  // namespace blocksim
