// What a run executes and records: blocks that reach no state and no recorded scope are not run, a run may
// record only some scopes (the tuner does), and a RunMonitor may stop it.
#include <gtest/gtest.h>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// x' = -x + step (at 1.5 s), x(0) = 1; `near` scopes x, `far` scopes 3 x through a gain, and `bad` (sqrt of a
// negative number, NaN from t = 0) feeds only a terminator.
const char* kTwoScopes = R"yaml(name: two_scopes
solver: {method: rk4, t_end: 2.0, dt: 0.01}
blocks:
  - {name: u, type: step, params: {time: 1.5, initial: 0, final: 1}}
  - {name: sum, type: sum, params: {signs: "+-"}}
  - {name: x, type: integrator, params: {x0: 1}}
  - {name: g, type: gain, params: {k: 3}}
  - {name: bad, type: function, params: {expr: "sqrt(u0 - 5)"}}
  - {name: sink, type: terminator}
  - {name: near, type: scope, params: {labels: [x]}}
  - {name: far, type: scope, params: {labels: [y]}}
connections: [u -> sum.u1, x -> sum.u2, sum -> x, x -> near, x -> g, g -> far, x -> bad, bad -> sink]
)yaml";

int log_index(const Context& ctx, const std::string& scope) {
  for (size_t i = 0; i < ctx.logs().size(); ++i)
    if (ctx.diagram().block(ctx.logs()[i].block).name == scope) return static_cast<int>(i);
  return -1;
}

TEST(RunSelection, ABlockThatFeedsOnlyATerminatorIsNotRun) {
  TempDir dir;
  auto d = testing::load_text(dir, kTwoScopes);
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  // `bad` is NaN from the start; nothing observable depends on it, so it is pruned and the run succeeds.
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(testing::column(ctx, "near", "x").size(), 201u);

  // Wired to a scope, the same block is run and stops the run.
  std::string wired = kTwoScopes;
  wired.replace(wired.find("bad -> sink"), 11, "bad -> far");
  wired.replace(wired.find("g -> far, "), 10, "g -> sink, ");
  auto d2 = testing::load_text(dir, wired);
  Context ctx2(d2);
  const RunResult r2 = simulate(ctx2, d2->solver());
  EXPECT_FALSE(r2.ok);
  EXPECT_EQ(r2.block, "bad");
}

TEST(RunSelection, RecordingOneScopeGivesItsFullRunColumnBitForBit) {
  TempDir dir;
  auto d = testing::load_text(dir, kTwoScopes);
  Context all(d), one(d);
  ASSERT_TRUE(simulate(all, d->solver()).ok);
  RunOptions opt;
  opt.scopes = {log_index(one, "near")};
  ASSERT_TRUE(simulate(one, d->solver(), opt).ok);
  EXPECT_EQ(testing::column(one, "near", "x"), testing::column(all, "near", "x"));
  EXPECT_EQ(one.logs()[static_cast<size_t>(log_index(one, "far"))].rows(), 0u);
  // far = 3 x where it was recorded.
  const auto x = testing::column(all, "near", "x"), y = testing::column(all, "far", "y");
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(y[i], 3 * x[i]);
}

// Stops once x has fallen below 0.5: x = exp(-t) before the step, so at the first logged row after
// ln 2 = 0.693 s.
class StopBelow final : public RunMonitor {
 public:
  bool keep_going(const Context& ctx, double /*t*/) override {
    ++calls;
    const ScopeLog& log = ctx.logs()[0];
    return log.at(log.rows() - 1, 1) >= 0.5;
  }
  int calls = 0;
};

TEST(RunSelection, AMonitorStopsTheRunAfterTheRowItSaw) {
  TempDir dir;
  auto d = testing::load_text(dir, kTwoScopes);
  Context ctx(d);
  StopBelow stop;
  RunOptions opt;
  opt.monitor = &stop;
  const RunResult r = simulate(ctx, d->solver(), opt);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.stopped);
  EXPECT_TRUE(r.block.empty());  // not a block's fault
  EXPECT_NEAR(r.t, 0.7, 1e-12);  // x(0.69) = 0.5016 > 0.5 > x(0.70) = 0.4966
  EXPECT_EQ(stop.calls, 71);     // one call per recorded row, t = 0 … 0.70
  EXPECT_EQ(testing::column(ctx, "near", "x").size(), 71u);
}

}  // namespace
}  // namespace blocksim
