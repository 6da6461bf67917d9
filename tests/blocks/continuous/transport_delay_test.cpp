#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// By hand: points (0, [1, 10]), (0.1, [2, 20]), (0.2, [4, 40]) recorded; delay 0.3.
TEST(TransportDelayBlock, InitialOutputThenTheRecordedInputInterpolated) {
  BlockHarness h(make_block("transport_delay", "{delay: 0.3, initial_output: [5, 6]}"), {2});
  EXPECT_EQ(h.info().sample_time, SampleTime::Continuous);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  EXPECT_EQ(h.block().max_step(), 0.3);
  EXPECT_EQ(h.breakpoints(1.0), (std::vector<double>{0.3}));
  EXPECT_EQ(h.outputs(0), (std::vector<double>{5, 6}));
  const double t[] = {0, 0.1, 0.2};
  const std::vector<double> u[] = {{1, 10}, {2, 20}, {4, 40}};
  for (int k = 0; k < 3; ++k) {
    h.set_input(0, u[k]);
    h.update(t[k]);
  }
  EXPECT_EQ(h.outputs(0.2), (std::vector<double>{5, 6}));  // t < delay
  // t = delay: a major step takes u(0); a solver stage ending its step there the value before the edge.
  EXPECT_EQ(h.outputs(0.3), (std::vector<double>{1, 10}));
  EXPECT_EQ(h.outputs(0.3, 0.2, false), (std::vector<double>{5, 6}));
  EXPECT_EQ(h.outputs(0.4), (std::vector<double>{2, 20}));  // 0.4 - 0.3 misses 0.1 by an ulp: exact anyway
  EXPECT_DOUBLE_EQ(h.outputs(0.35)[0], 1.5);
  EXPECT_DOUBLE_EQ(h.output()[1], 15);
  EXPECT_DOUBLE_EQ(h.outputs(0.475)[0], 3.5);                // s = 0.175: 3/4 of the way from 2 to 4
  EXPECT_EQ(h.outputs(0.55), (std::vector<double>{4, 40}));  // past the newest point: held
}

TEST(TransportDelayBlock, WithoutInterpolationHoldsThePointBeforeAndItsLeftLimitAtStages) {
  BlockHarness h(make_block("transport_delay", "{delay: 0.3, interpolate: false}"), {1});
  const double t[] = {0, 0.1, 0.2};
  for (int k = 0; k < 3; ++k) {
    h.set_input(0, {static_cast<double>(k + 1)});
    h.update(t[k]);
  }
  EXPECT_EQ(h.outputs(0.39)[0], 1);
  EXPECT_EQ(h.outputs(0.4)[0], 2);               // a major step at s = 0.1: the point there
  EXPECT_EQ(h.outputs(0.4, 0.35, false)[0], 1);  // a stage ending at it: the value held before
}

TEST(TransportDelayBlock, PerElementDelaysAndZeroDelayHoldsThePreviousMajorStep) {
  BlockHarness h(make_block("transport_delay", "{delay: [0, 0.1], initial_output: -1}"), {2});
  EXPECT_EQ(h.block().max_step(), 0.1);                    // the shortest nonzero delay
  EXPECT_EQ(h.outputs(0), (std::vector<double>{-1, -1}));  // nothing recorded yet, and t < 0.1
  h.set_input(0, {3, 4});
  h.update(0);
  h.set_input(0, {5, 6});
  h.update(0.05);
  EXPECT_EQ(h.outputs(0.05), (std::vector<double>{5, -1}));  // delay 0: u of the last recorded step
  EXPECT_EQ(h.outputs(0.1), (std::vector<double>{5, 4}));
  EXPECT_DOUBLE_EQ(h.outputs(0.125)[1], 5);  // s = 0.025, halfway from 4 to 6
}

TEST(TransportDelayBlock, AnOverwrittenPointThatIsNeededGivesNaN) {
  BlockHarness h(make_block("transport_delay", "{delay: 0.3, buffer_size: 2}"), {1});
  for (double t : {0.0, 0.1, 0.2}) {
    h.set_input(0, {t});
    h.update(t);  // 0.2 overwrites the point at 0
  }
  EXPECT_DOUBLE_EQ(h.outputs(0.45)[0], 0.15);   // s = 0.15, between the two points still kept
  EXPECT_TRUE(std::isnan(h.outputs(0.35)[0]));  // s = 0.05 needs the point at 0
  EXPECT_EQ(h.outputs(0.25)[0], 0);             // t < delay needs no history
}

TEST(TransportDelayBlock, RefusesBadParameters) {
  testing::expect_input_errors("transport_delay",
                               {"{delay: -0.1}", "{delay: [0.1, -1]}", "{buffer_size: 1}"});
  EXPECT_TRUE(testing::refused_with("transport_delay", "{delay: [0.1, 0.2]}", {3}, "input u has width 3"));
  EXPECT_TRUE(testing::refused_with("transport_delay", "{buffer_size: 10000000}", {1}, "1e7 stored values"));
  EXPECT_THROW(BlockHarness(make_block("transport_delay", "{}"), {1}, /*period=*/0.1), InputError);
}

// The loop x' = sin(3 t) - d, d = delay(x): no algebraic loop (the delay has no feedthrough). Under rk4 at
// dt = 0.01 a delay of 30 steps reads x at the major step 30 steps before, to the bit, and 0.25 before.
TEST(TransportDelayBlock, UnderRk4AWholeNumberOfStepsIsTheShiftedInputToTheBit) {
  const auto c = testing::run_and_read(R"(name: td
solver: {method: rk4, t_end: 2.0, dt: 0.01}
blocks:
  - {name: drive, type: sine, params: {frequency: 3}}
  - {name: sum, type: sum, params: {signs: "+-"}}
  - {name: x, type: integrator, params: {x0: 1}}
  - {name: dl, type: transport_delay, params: {delay: 0.3, initial_output: 0.25}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [x, d]}}
connections: [drive -> sum.u1, dl -> sum.u2, sum -> x, x -> dl, x -> scope.u1, dl -> scope.u2]
)", "scope", {"t", "x", "d"});
  const auto& t = c[0], &x = c[1], &y = c[2];
  ASSERT_EQ(t.size(), 201u);
  for (size_t k = 0; k < t.size(); ++k) {
    if (k < 30) {
      EXPECT_EQ(y[k], 0.25) << "t = " << t[k];
    } else {
      EXPECT_EQ(y[k], x[k - 30]) << "t = " << t[k];
    }
  }
  // x moved: the shifted values are not all one number (x(0.3) ~ 1.1, x(1.7) below 0.8).
  EXPECT_GT(std::abs(x[170] - x[30]), 0.1);
}

// sin(t) delayed by 0.237 (no multiple of anything) under dopri5: no states, so every step is one log
// interval h = 0.05 (the delay's own step limit, 0.237, is longer) and the delay interpolates linearly
// between points h apart: |y - sin(t - 0.237)| <= h^2/8 max|u''| = 0.05^2 / 8 = 3.1e-4 with u'' = -sin.
TEST(TransportDelayBlock, ASineUnderDopri5IsWithinTheLinearInterpolationBound) {
  const auto c = testing::run_and_read(R"(name: td
solver: {method: dopri5, t_end: 10.0, log_dt: 0.05}
blocks:
  - {name: u, type: sine}
  - {name: dl, type: transport_delay, params: {delay: 0.237, initial_output: 2}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y]}}
connections: [u -> dl, dl -> scope]
)", "scope", {"t", "y"});
  const auto& t = c[0], &y = c[1];
  ASSERT_EQ(t.size(), 201u);
  const double h = 0.05, bound = h * h / 8;
  double worst = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < 0.237) {
      EXPECT_EQ(y[k], 2) << "t = " << t[k];
      continue;
    }
    const double err = std::abs(y[k] - std::sin(t[k] - 0.237));
    EXPECT_LE(err, bound) << "t = " << t[k];
    worst = std::max(worst, err);
  }
  // s = t - 0.237 sits 0.013 past a point (0.037 before the next): the error is (0.013)(0.037)/2 |sin|,
  // 2.4e-4 at the sine's peak, which the rows near t = pi/2 + 0.237 come within 1% of.
  EXPECT_NEAR(worst, 0.013 * 0.037 / 2, 0.01 * 0.013 * 0.037 / 2);
}

// The delay limits a variable-step solver's step to itself (Block::max_step joins solver.max_step): a
// 0.02 s delay makes at least 50 steps of a 1 s run that would otherwise take two (log_dt 0.5).
TEST(TransportDelayBlock, LimitsTheVariableStepSolversStepToTheDelay) {
  testing::TempDir dir;
  for (const char* method : {"dopri5", "bdf"}) {
    auto d = testing::load_text(dir, std::string("name: td\nsolver: {method: ") + method +
                                         R"(, t_end: 1.0, log_dt: 0.5}
blocks:
  - {name: u, type: constant, params: {value: 1}}
  - {name: x, type: integrator}
  - {name: dl, type: transport_delay, params: {delay: 0.02}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [x, y]}}
connections: [u -> x, x -> dl, x -> scope.u1, dl -> scope.u2]
)");
    Context ctx(d);
    const RunResult r = simulate(ctx, d->solver());
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_GE(r.stats.steps, 50) << method;
    // x = t exactly, so y = t - 0.02 at the log rows (linear interpolation of a line)
    EXPECT_NEAR(testing::column(ctx, "scope", "y").back(), 0.98, 1e-9) << method;
  }
}

// The loop of the rk4 test with a delay of 1 s = 10 steps of 0.1: a stage at t_k + 0.05 reads
// t_k - 0.95, between the points 10 and 9 steps back, so the buffer must keep 11 points. With 10 the run
// stops where the first stage after t = 1 (the step whose point overwrote t = 0) needs t = 0.05, and
// the NaN reaches the integrator's state at the next major step, t = 1.1.
TEST(TransportDelayBlock, ABufferTooShortStopsTheRunNamingBlockTimeAndSize) {
  testing::TempDir dir;
  const auto diagram = [&](int buffer_size) {
    return testing::load_text(dir, R"(name: td
solver: {method: rk4, t_end: 3.0, dt: 0.1}
blocks:
  - {name: drive, type: sine, params: {frequency: 3}}
  - {name: sum, type: sum, params: {signs: "+-"}}
  - {name: x, type: integrator, params: {x0: 1}}
  - {name: dl, type: transport_delay, params: {delay: 1, buffer_size: )" +
                                       std::to_string(buffer_size) + R"(}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [x, d]}}
connections: [drive -> sum.u1, dl -> sum.u2, sum -> x, x -> dl, x -> scope.u1, dl -> scope.u2]
)");
  };
  {
    auto d = diagram(10);
    Context ctx(d);
    const RunResult r = simulate(ctx, d->solver());
    ASSERT_FALSE(r.ok);
    EXPECT_EQ(r.block, "dl");
    EXPECT_EQ(r.message,
              "block 'dl': needs its input from longer ago than its buffer keeps (raise buffer_size to at "
              "least 11) at t=1.1");
  }
  {
    auto d = diagram(11);
    Context ctx(d);
    const RunResult r = simulate(ctx, d->solver());
    EXPECT_TRUE(r.ok) << r.message;
  }
}

}  // namespace
}  // namespace blocksim
