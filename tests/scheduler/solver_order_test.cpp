// Order of accuracy of the solvers on x' = -x (x(t) = e^-t) and on the harmonic oscillator, and dopri5
// meeting its tolerance. Halving dt must divide the error by 2^p.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/run_helpers.hpp"
#include "util/number_format.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// x'' = -x, x(0) = 1, x'(0) = 0  ->  x = cos t.
std::string oscillator(const std::string& method, double dt) {
  return "name: osc\nsolver: {method: " + method + ", t_end: 2.0, dt: " + std::to_string(dt) +
         ", log_dt: 0.5, rtol: 1.0e-9, atol: 1.0e-12}\n" + R"(blocks:
  - {name: x, type: integrator, params: {x0: 1.0}}
  - {name: v, type: integrator, params: {x0: 0.0}}
  - {name: neg, type: gain, params: {k: -1.0}}
  - {name: scope, type: scope, params: {labels: [x]}}
connections: [v -> x, x -> neg, neg -> v, x -> scope]
)";
}

double final_error(const std::string& method, double dt) {
  TempDir dir;
  auto d = testing::load_text(dir, oscillator(method, dt));
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  EXPECT_TRUE(r.ok) << r.message;
  const auto x = testing::column(ctx, "scope", "x");
  return std::abs(x.back() - std::cos(2.0));
}

double observed_order(const std::string& method, double dt) {
  return std::log2(final_error(method, dt) / final_error(method, dt / 2));
}

TEST(SolverOrder, EulerIsFirstOrder) {
  EXPECT_NEAR(observed_order("euler", 0.01), 1.0, 0.05);
}

TEST(SolverOrder, Rk4IsFourthOrder) {
  EXPECT_NEAR(observed_order("rk4", 0.05), 4.0, 0.1);
}

TEST(SolverOrder, Dopri5MeetsItsTolerance) {
  const double err = final_error("dopri5", 0.1);
  EXPECT_LT(err, 1e-8);
  EXPECT_GT(err, 0.0);  // it really integrated (an exact answer would mean the test measures nothing)
}

TEST(SolverOrder, Dopri5ErrorFollowsTheTolerance) {
  auto err_at = [](double rtol) {
    TempDir dir;
    std::string text = oscillator("dopri5", 0.1);
    text.replace(text.find("rtol: 1.0e-9"), 12, "rtol: " + format_number(rtol));
    auto d = testing::load_text(dir, text);
    Context ctx(d);
    EXPECT_TRUE(simulate(ctx, d->solver()).ok);
    return std::abs(testing::column(ctx, "scope", "x").back() - std::cos(2.0));
  };
  const double loose = err_at(1e-4), tight = err_at(1e-8);
  EXPECT_LT(tight, loose / 100);  // four decades of tolerance buy at least two of accuracy
  EXPECT_LT(loose, 1e-3);
}

TEST(SolverOrder, Dopri5LandsExactlyOnLogTimes) {
  TempDir dir;
  auto d = testing::load_text(dir, oscillator("dopri5", 0.1));
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  EXPECT_EQ(testing::column(ctx, "scope", "t"), (std::vector<double>{0, 0.5, 1.0, 1.5, 2.0}));
}

}  // namespace
}  // namespace blocksim
