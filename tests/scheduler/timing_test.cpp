// Breakpoints and multirate: a step edge is never smeared across a solver step, discrete blocks fire at
// their hits and hold in between, a discrete block's offset is respected.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// The integral of a unit step at t = 0.55 is max(0, t - 0.55): exact for any solver that lands on the edge,
// even though 0.55 is not on the dt = 0.1 grid.
TEST(Timing, StepEdgeIsNotSmeared) {
  for (const std::string method : {"euler", "rk4", "dopri5"}) {
    TempDir dir;
    auto d = testing::load_text(dir, "name: s\nsolver: {method: " + method + R"(, t_end: 1.0, dt: 0.1}
blocks:
  - {name: u, type: step, params: {time: 0.55, initial: 0, final: 1}}
  - {name: i, type: integrator, params: {x0: 0}}
  - {name: scope, type: scope, params: {labels: [y]}}
connections: [u -> i, i -> scope]
)");
    Context ctx(d);
    ASSERT_TRUE(simulate(ctx, d->solver()).ok);
    const auto t = testing::column(ctx, "scope", "t");
    const auto y = testing::column(ctx, "scope", "y");
    ASSERT_EQ(t.size(), 11u) << method;
    for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(y[k], std::max(0.0, t[k] - 0.55), 1e-12) << method << " t=" << t[k];
  }
}

// A zero-order hold at 10 ms on a ramp sampled every 1 ms: the held value is the ramp at the last hit.
TEST(Timing, DiscreteBlocksHoldBetweenHits) {
  TempDir dir;
  auto d = testing::load_text(dir, R"(name: zoh
solver: {method: rk4, t_end: 0.05, dt: 0.001}
blocks:
  - {name: r, type: ramp, params: {slope: 1, start: 0, initial: 0}}
  - {name: h, type: zero_order_hold, sample_time: [0.01, 0.002]}
  - {name: scope, type: scope, params: {labels: [r, h]}}
connections: [r -> h, r -> scope.u1, h -> scope.u2]
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t");
  const auto h = testing::column(ctx, "scope", "h");
  ASSERT_EQ(t.size(), 51u);  // every 1 ms from 0 to 0.05: an empty or short log would pass the loop below
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(t[k], 0.001 * static_cast<double>(k), 1e-12);
    // hits at 0.002, 0.012, 0.022, …; before the first hit the hold shows its initial 0
    const double last_hit = t[k] < 0.002 - 1e-12 ? 0.0 : 0.002 + 0.01 * std::floor((t[k] - 0.002 + 1e-12) / 0.01);
    EXPECT_NEAR(h[k], last_hit, 1e-12) << "t=" << t[k];
  }
}

// The multirate example: a 1 kHz PI controller on a continuous plant at 0.1 ms; its output changes only on
// the millisecond grid.
TEST(Timing, ControllerOutputChangesOnlyAtItsHits) {
  auto d = Diagram::load(std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/examples/multirate_pi.yaml");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t");
  const auto u = testing::column(ctx, "scope", "u");
  int changes = 0;
  for (size_t k = 1; k < t.size(); ++k) {
    if (u[k] != u[k - 1]) {
      ++changes;
      const double ms = t[k] * 1000;
      EXPECT_NEAR(ms, std::round(ms), 1e-6) << "u changed between hits at t=" << t[k];
    }
  }
  EXPECT_GT(changes, 100);
}

}  // namespace
}  // namespace blocksim
