#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(IntegratorBlock, StateStartsAtX0OutputIsStateDerivativeIsInput) {
  BlockHarness h(make_block("integrator", "{x0: 2}"), {1});
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  ASSERT_EQ(h.x().size(), 1u);
  EXPECT_EQ(h.x()[0], 2);
  EXPECT_EQ(h.outputs(0)[0], 2);
  h.set_input(0, {3});
  EXPECT_EQ(h.derivatives(0)[0], 3);
}

TEST(IntegratorBlock, WidthFollowsTheInputOrX0) {
  BlockHarness inherited(make_block("integrator", "{}"), {3});
  EXPECT_EQ(inherited.x().size(), 3u);
  auto block = make_block("integrator", "{x0: [1, 2]}");
  EXPECT_EQ(block->output_ports()[0].width, 2);  // fixed before any wiring: settles feedback loops
  BlockHarness fixed(std::move(block), {2});
  EXPECT_EQ(fixed.x(), (std::vector<double>{1, 2}));
  EXPECT_THROW(BlockHarness(make_block("integrator", "{x0: [1, 2]}"), {3}), InputError);
}

// Simulink's limited integrator: on a limit, an input pushing outward is ignored, one pulling back is not.
TEST(IntegratorBlock, LimitsStopOutwardMotionOnly) {
  BlockHarness h(make_block("integrator", "{lower: -1, upper: 1}"), {1});
  auto xdot = [&](double x, double u) {
    h.x()[0] = x;
    h.set_input(0, {u});
    return h.derivatives(0)[0];
  };
  EXPECT_EQ(xdot(1, 2), 0);
  EXPECT_EQ(xdot(1, -2), -2);
  EXPECT_EQ(xdot(-1, -0.5), 0);
  EXPECT_EQ(xdot(-1, 0.5), 0.5);
  EXPECT_EQ(xdot(0.3, 7), 7);
}

TEST(IntegratorBlock, ConstrainClampsStateAndOutputNeverLeavesTheLimits) {
  BlockHarness h(make_block("integrator", "{lower: [-1, 0], upper: [1, 5]}"), {2});
  h.x() = {1.5, -0.1};
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 0}));  // a solver stage that overshot
  h.constrain();
  EXPECT_EQ(h.x(), (std::vector<double>{1, 0}));
}

// Forward Euler through the block with u = 1 from 0, upper limit 0.5: the state rises as t until 0.5 and
// stays there; then u = -1 pulls it down at once (no wind-up).
TEST(IntegratorBlock, IntegratesUpToTheLimitAndLeavesItImmediately) {
  BlockHarness h(make_block("integrator", "{upper: 0.5}"), {1});
  const double dt = 0.01;
  h.set_input(0, {1});
  for (int k = 0; k < 100; ++k) {
    h.x()[0] += dt * h.derivatives(k * dt)[0];
    h.constrain();
    if (k == 29) {
      EXPECT_NEAR(h.x()[0], 0.3, 1e-12);
    }
  }
  EXPECT_EQ(h.x()[0], 0.5);
  h.set_input(0, {-1});
  h.x()[0] += dt * h.derivatives(1.0)[0];
  EXPECT_NEAR(h.x()[0], 0.49, 1e-15);
}

TEST(IntegratorBlock, InconsistentLimitsAreInputErrors) {
  EXPECT_THROW(BlockHarness(make_block("integrator", "{lower: 1, upper: 0}"), {1}), InputError);
  EXPECT_THROW(BlockHarness(make_block("integrator", "{x0: 2, upper: 1}"), {1}), InputError);
  EXPECT_THROW(make_block("integrator", "{x0: [1, 2], lower: [0, 0, 0]}"), InputError);
}

}  // namespace
}  // namespace blocksim
