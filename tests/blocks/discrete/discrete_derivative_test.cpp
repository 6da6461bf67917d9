#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// Driven as the simulator does at each hit: outputs, then update.

// u = 3 + 2 t sampled at T = 0.25 (every number exact in binary): y[0] = 0 (no difference yet, and the
// non-zero start gives no kick), then exactly the slope 2.
TEST(DiscreteDerivativeBlock, RampGivesExactlyItsSlopeAfterTheFirstSample) {
  const double T = 0.25;
  BlockHarness h(make_block("discrete_derivative", "{}"), {1}, T);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  for (int k = 0; k < 10; ++k) {
    const double t = k * T;
    h.set_input(0, {3 + 2 * t});
    EXPECT_EQ(h.hit(t)[0], k == 0 ? 0.0 : 2.0) << "hit " << k;
  }
}

TEST(DiscreteDerivativeBlock, ConstantNonZeroInputGivesZero) {
  BlockHarness h(make_block("discrete_derivative", "{tau: 0.05}"), {2}, 0.001);
  h.set_input(0, {1.3, -40});
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(h.hit(k * 0.001), (std::vector<double>{0, 0})) << "hit " << k;
  }
}

// With the filter, a ramp of slope s from a non-zero start makes d a step of height s at k = 1 (d[0] = 0),
// so y is the filter's step response from y[-1] = 0: y[k] = s (1 - a^k), a = exp(-T/tau).
TEST(DiscreteDerivativeBlock, FilteredRampIsTheFilterStepResponse) {
  const double T = 0.125, tau = 0.5, s = 4;
  const double a = std::exp(-T / tau);
  BlockHarness h(make_block("discrete_derivative", "{tau: 0.5}"), {1}, T);
  for (int k = 0; k < 40; ++k) {
    const double t = k * T;
    h.set_input(0, {5 + s * t});
    EXPECT_NEAR(h.hit(t)[0], s * (1 - std::pow(a, k)), 1e-12) << "hit " << k;
  }
}

TEST(DiscreteDerivativeBlock, PerComponentTimeConstants) {
  const double T = 0.125;
  BlockHarness h(make_block("discrete_derivative", "{tau: [0, 0.25]}"), {2}, T);
  const double a = std::exp(-T / 0.25);
  h.set_input(0, {1, 1});
  h.hit(0);
  h.set_input(0, {1.5, 1.5});  // difference 0.5 in T = 0.125: d = 4
  const auto y = h.outputs(T);
  EXPECT_EQ(y[0], 4);
  EXPECT_NEAR(y[1], 4 * (1 - a), 1e-15);
}

TEST(DiscreteDerivativeBlock, BadParametersAreInputErrors) {
  EXPECT_THROW(make_block("discrete_derivative", "{tau: -1}"), InputError);
  EXPECT_THROW(BlockHarness(make_block("discrete_derivative", "{tau: [0, 1]}"), {3}, 0.1), InputError);
}

}  // namespace
}  // namespace blocksim
