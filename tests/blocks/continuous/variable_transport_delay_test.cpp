#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// By hand: points (0, 1), (0.1, 2), (0.2, 4) recorded; the delay is the second input.
TEST(VariableTransportDelayBlock, ReadsTheHistoryAtTheInputDelayClampedToItsRange) {
  BlockHarness h(make_block("variable_transport_delay", "{max_delay: 0.25, initial_output: 7}"), {1, 1});
  EXPECT_EQ(h.info().sample_time, SampleTime::Continuous);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  EXPECT_TRUE(h.block().input_ports()[1].feedthrough);  // y reads tau as it is
  EXPECT_EQ(h.block().max_step(), 0);
  const double t[] = {0, 0.1, 0.2};
  const double u[] = {1, 2, 4};
  for (int k = 0; k < 3; ++k) {
    h.set_input(0, {u[k]});
    h.update(t[k]);
  }
  const auto at = [&](double time, double tau) {
    h.set_input(1, {tau});
    return h.outputs(time)[0];
  };
  EXPECT_EQ(at(0.2, 0.1), 2);
  EXPECT_DOUBLE_EQ(at(0.2, 0.15), 1.5);
  EXPECT_EQ(at(0.2, 0.3), 7);           // clamped to 0.25: s = -0.05 < 0
  EXPECT_DOUBLE_EQ(at(0.3, 1e9), 1.5);  // clamped to 0.25: s = 0.05, halfway from 1 to 2
  EXPECT_EQ(at(0.25, -3), 4);           // clamped to 0: the newest point, held
  EXPECT_EQ(at(0.2, 0.2), 1);
}

TEST(VariableTransportDelayBlock, OneDelayPerElementOrOneForAll) {
  BlockHarness h(make_block("variable_transport_delay", "{max_delay: 1}"), {2, 2});
  h.set_input(0, {1, 10});
  h.update(0);
  h.set_input(0, {3, 30});
  h.update(0.1);
  h.set_input(1, {0.1, 0.05});
  EXPECT_EQ(h.outputs(0.1)[0], 1);
  EXPECT_DOUBLE_EQ(h.output()[1], 20);
  EXPECT_TRUE(testing::refused_with("variable_transport_delay", "{}", {3, 2}, "input tau has width 2"));
  EXPECT_TRUE(testing::refused_with("variable_transport_delay", "{initial_output: [0, 0]}", {3, 1},
                                    "input u has width 3"));
  testing::expect_input_errors("variable_transport_delay", {"{max_delay: -1}", "{buffer_size: 0}"});
  EXPECT_THROW(BlockHarness(make_block("variable_transport_delay", "{}"), {1, 1}, /*period=*/0.1),
               InputError);
}

// u = sin(t) through tau(t) = 0.1 + 0.2 t, clamped at max_delay = 0.4 from t = 1.5 on, under rk4 at
// dt = 0.01: y = sin(t - tau(t)) once t - tau(t) >= 0 (t >= 0.125), initial_output before. The history is
// the sine at the major steps, so the error is linear interpolation's, h^2/8 = 1.25e-5 at most.
TEST(VariableTransportDelayBlock, ARampDelayReadsTheInputAtTMinusTauOfT) {
  const auto c = testing::run_and_read(R"(name: vtd
solver: {method: rk4, t_end: 3.0, dt: 0.01}
blocks:
  - {name: u, type: sine}
  - {name: tau, type: ramp, params: {slope: 0.2, initial: 0.1, start: 0}}
  - {name: dl, type: variable_transport_delay, params: {max_delay: 0.4, initial_output: -2}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y, tau]}}
connections: [u -> dl.u, tau -> dl.tau, dl -> scope.u1, tau -> scope.u2]
)", "scope", {"t", "y", "tau"});
  const auto& t = c[0], &y = c[1], &tau = c[2];
  ASSERT_EQ(t.size(), 301u);
  double worst = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double want_tau = std::min(0.1 + 0.2 * t[k], 0.4);
    ASSERT_NEAR(tau[k], 0.1 + 0.2 * t[k], 1e-12) << "t = " << t[k];  // the ramp, unclamped
    if (t[k] - want_tau < -1e-12) {
      EXPECT_EQ(y[k], -2) << "t = " << t[k];
      continue;
    }
    const double err = std::abs(y[k] - std::sin(t[k] - want_tau));
    EXPECT_LE(err, 0.01 * 0.01 / 8) << "t = " << t[k];
    worst = std::max(worst, err);
  }
  EXPECT_GT(worst, 0);  // it interpolates: t - tau(t) falls between the steps for most t
}

}  // namespace
}  // namespace blocksim
