// A discrete block between its hits under the variable-step solvers: it holds the output of its last hit in
// every log row (also the rows CVODE interpolates between its steps), and the jump of that output at a hit
// restarts CVODE, whose history no longer fits the derivative after it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// u = the clock sampled every 0.1 s (u = t_k on [t_k, t_k + 0.1)), into y' = -y + u from y(0) = 0. By hand,
// on each interval y(t) = t_k + (y_k - t_k) exp(-(t - t_k)), and so y_{k+1} = t_k + (y_k - t_k) exp(-0.1).
std::string diagram(const std::string& method) {
  return "name: held\nsolver: {method: " + method + R"(, t_end: 2.0, log_dt: 0.01, rtol: 1.0e-9, atol: 1.0e-12}
blocks:
  - {name: clock, type: clock}
  - {name: u, type: gain, params: {k: 1}, sample_time: 0.1}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 1]}}
  - {name: scope, type: scope, params: {labels: [u, y]}}
connections: [clock -> u, u -> plant, u -> scope.u1, plant -> scope.u2]
)";
}

TEST(DiscreteUnderVariableStep, HoldsBetweenHitsAndRestartsAtTheJumps) {
  for (const std::string method : {"bdf", "adams", "dopri5"}) {
    TempDir dir;
    auto d = testing::load_text(dir, diagram(method));
    Context ctx(d);
    const RunResult r = simulate(ctx, d->solver());
    ASSERT_TRUE(r.ok) << method << ": " << r.message;
    const auto t = testing::column(ctx, "scope", "t");
    const auto u = testing::column(ctx, "scope", "u");
    const auto y = testing::column(ctx, "scope", "y");
    ASSERT_EQ(t.size(), 201u) << method;
    int hits = 0;
    double yk = 0;  // y at the last hit, by the recursion above
    for (size_t row = 0; row < t.size(); ++row) {
      const int k = static_cast<int>(std::floor(t[row] / 0.1 + 1e-9));
      for (; hits < k; ++hits) yk = 0.1 * hits + (yk - 0.1 * hits) * std::exp(-0.1);
      const double tk = 0.1 * k;
      // The hit time as the engine reaches it: held exactly until the next hit.
      EXPECT_NEAR(u[row], tk, 1e-12) << method << " t=" << t[row];
      EXPECT_NEAR(y[row], tk + (yk - tk) * std::exp(-(t[row] - tk)), 2e-8) << method << " t=" << t[row];
    }
  }
}

}  // namespace
}  // namespace blocksim
