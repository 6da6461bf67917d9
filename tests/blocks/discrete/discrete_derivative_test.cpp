#include <gtest/gtest.h>

#include <cmath>

#include "scheduler/context.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"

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

// The pole exp(-T/tau) is the run's: a Context given another tau and another sample_time than the compiled
// diagram's filters a ramp of slope 4 with those, y[k] = 4 (1 - a^k), a = exp(-T/tau), at every hit k T.
TEST(DiscreteDerivativeBlock, ARunsTunedTauAndPeriodSetThePole) {
  testing::TempDir dir;
  const auto d = testing::load_text(dir, R"(name: d
parameters: {tau: 0.5, Ts: 0.125}
solver: {method: rk4, t_end: 1.0, dt: 0.0625}
blocks:
  - {name: u, type: ramp, params: {slope: 4, initial: 5}}
  - {name: v, type: discrete_derivative, sample_time: $Ts, params: {tau: $tau}}
  - {name: scope, type: scope, params: {labels: [y]}}
connections: [u -> v, v -> scope]
)");
  // The compiled values, then tau alone and T alone changed (each a different a).
  for (const auto& [tau, T] : {std::pair{0.5, 0.125}, std::pair{0.125, 0.125}, std::pair{0.5, 0.0625}}) {
    SCOPED_TRACE("tau = " + std::to_string(tau) + ", T = " + std::to_string(T));
    Context ctx(d, ParameterSet::from_set_args({"tau=" + std::to_string(tau), "Ts=" + std::to_string(T)}));
    ASSERT_TRUE(simulate(ctx, d->solver()).ok);
    const auto t = testing::column(ctx, "scope", "t"), y = testing::column(ctx, "scope", "y");
    ASSERT_EQ(t.size(), 17u);
    const double a = std::exp(-T / tau);
    for (size_t r = 0; r < t.size(); ++r) {
      const double k = std::floor(t[r] / T + 1e-9);  // the last hit at or before the row
      EXPECT_NEAR(y[r], 4 * (1 - std::pow(a, k)), 1e-12) << "t = " << t[r];
    }
  }
}

TEST(DiscreteDerivativeBlock, BadParametersAreInputErrors) {
  EXPECT_THROW(make_block("discrete_derivative", "{tau: -1}"), InputError);
  EXPECT_THROW(BlockHarness(make_block("discrete_derivative", "{tau: [0, 1]}"), {3}, 0.1), InputError);
}

}  // namespace
}  // namespace blocksim
