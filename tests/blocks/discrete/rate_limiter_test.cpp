#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;

// Driven as the simulator does at each hit: outputs, then update.

// A unit step at t = 0 from y0 = 0 with rising = 2/s, T = 0.1: the output is the ramp of slope 2 sampled at
// the hits, limited from y[-1] = y0, so y(t_k) = 2 (t_k + T) until it reaches 1 at t = 0.4, then 1.
TEST(RateLimiterBlock, RisingStepGivesARampOfSlopeRising) {
  const double T = 0.1;
  BlockHarness h(make_block("rate_limiter", "{rising: 2, falling: -3}"), {1}, T);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  h.set_input(0, {1});
  for (int k = 0; k < 10; ++k) {
    const double t = k * T;
    EXPECT_NEAR(h.hit(t)[0], std::min(2 * (t + T), 1.0), 1e-12) << "hit " << k;
  }
  EXPECT_EQ(h.output()[0], 1);  // caught up: follows u exactly
}

// From y0 = 1 a step down to -1 with falling = -0.5/s, T = 0.2: y(t_k) = 1 - 0.5 (t_k + T) until -1 at t
// = 3.8.
TEST(RateLimiterBlock, FallingStepGivesARampOfSlopeFalling) {
  const double T = 0.2;
  BlockHarness h(make_block("rate_limiter", "{rising: 10, falling: -0.5, y0: 1}"), {1}, T);
  h.set_input(0, {-1});
  for (int k = 0; k < 25; ++k) {
    const double t = k * T;
    EXPECT_NEAR(h.hit(t)[0], std::max(1 - 0.5 * (t + T), -1.0), 1e-12) << "hit " << k;
  }
  EXPECT_EQ(h.output()[0], -1);
}

TEST(RateLimiterBlock, ChangesWithinTheLimitsPassUnchanged) {
  BlockHarness h(make_block("rate_limiter", "{rising: 1, falling: -1}"), {1}, 0.5);
  for (double u : {0.25, 0.5, 0.125, -0.25, 0.0}) {
    h.set_input(0, {u});
    EXPECT_EQ(h.hit(0)[0], u);
  }
}

TEST(RateLimiterBlock, PerComponentRates) {
  BlockHarness h(make_block("rate_limiter", "{rising: [1, 4], falling: [-2, -1], y0: [0, 1]}"), {2}, 0.25);
  h.set_input(0, {5, -5});
  EXPECT_EQ(h.hit(0), (std::vector<double>{0.25, 0.75}));
  h.set_input(0, {-5, 5});
  EXPECT_EQ(h.outputs(0.25), (std::vector<double>{-0.25, 1.75}));
}

TEST(RateLimiterBlock, BadParametersAreInputErrors) {
  expect_input_errors("rate_limiter",
                      {"{rising: -1}", "{falling: 1}", "{rising: [1, 2], falling: [-1, -2, -3]}"});
  EXPECT_THROW(BlockHarness(make_block("rate_limiter", "{y0: [0, 0]}"), {3}, 0.1), InputError);
}

}  // namespace
}  // namespace blocksim
