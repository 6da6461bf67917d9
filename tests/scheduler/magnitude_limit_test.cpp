// solver.max_magnitude: a state or signal past it stops the run like a NaN does, naming the block and the
// time, with the scopes valid up to there.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// x' = x, x(0) = 1 (x = e^t), logged every step.
std::string growth(const std::string& solver) {
  return "name: growth\nsolver: " + solver + R"(
blocks:
  - {name: x, type: integrator, params: {x0: 1}}
  - {name: twice, type: gain, params: {k: 2}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections: [x -> x.u, x -> twice, twice -> scope]
)";
}

TEST(MagnitudeLimit, StopsWhereTheSignalPassesIt) {
  TempDir dir;
  // 2 e^t passes 1e10 at t* = ln(5e9) = 22.33; rk4 at 0.01 s sees it at the first step after.
  auto d = testing::load_text(dir, growth("{method: rk4, t_end: 30.0, dt: 0.01, max_magnitude: 1.0e10}"));
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_FALSE(r.ok);
  const double t_star = std::log(5e9);
  EXPECT_GE(r.t, t_star);
  EXPECT_LT(r.t, t_star + 0.01 + 1e-9);
  EXPECT_EQ(r.block, "twice");  // its output passes the limit first (x is half of it)
  EXPECT_EQ(r.message.rfind("block 'twice' reached ", 0), 0u) << r.message;
  EXPECT_NE(r.message.find("(in its output), past solver.max_magnitude=1e+10"), std::string::npos)
      << r.message;
  // Every logged row is within the limit.
  for (double v : testing::column(ctx, "scope", "x")) EXPECT_LE(std::abs(v), 1e10);
}

TEST(MagnitudeLimit, AStateIsCheckedToo) {
  TempDir dir;
  // Nothing reads x's output but its own input: the state itself passes 1e6 at t = ln(1e6) = 13.8.
  auto d = testing::load_text(dir, R"(name: s
solver: {method: dopri5, t_end: 30.0, max_magnitude: 1.0e6}
blocks:
  - {name: x, type: integrator, params: {x0: 1}}
connections: [x -> x.u]
)");
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.block, "x");
  EXPECT_GE(r.t, std::log(1e6));
  EXPECT_LT(r.t, std::log(1e6) + 1.0);  // dopri5's step there is well below 1 s
}

TEST(MagnitudeLimit, TheDefaultLetsLargeFiniteValuesThrough) {
  TempDir dir;
  // e^200 = 7e86 is below the default 1e100.
  auto d = testing::load_text(dir, growth("{method: dopri5, t_end: 200.0, log_dt: 1.0, rtol: 1.0e-8}"));
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(testing::column(ctx, "scope", "x").back() / (2 * std::exp(200.0)), 1.0, 1e-6);
}

}  // namespace
}  // namespace blocksim
