#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(MemoryBlock, HoldsX0ThenTheLastUpdatedInput) {
  BlockHarness h(make_block("memory", "{x0: [1, 2]}"), {2});
  EXPECT_EQ(h.info().sample_time, SampleTime::Inherited);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  h.set_input(0, {5, 6});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 2}));
  h.update(0);
  EXPECT_EQ(h.outputs(0.1), (std::vector<double>{5, 6}));
  EXPECT_THROW(BlockHarness(make_block("memory", "{x0: [1, 2]}"), {3}), InputError);
}

// y = 1 - 0.5 memory(y) is an algebraic loop without the memory. With it, at each rk4 step
// y[k] = 1 - 0.5 y[k-1] from y[0] = 1 - 0.5 x0; and memory(clock) is t - dt.
TEST(MemoryBlock, BreaksAnAlgebraicLoopWithTheFixedStepRecurrence) {
  testing::TempDir dir;
  auto d = testing::load_text(dir, R"(name: mem
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: one, type: constant, params: {value: 1}}
  - {name: sum, type: sum, params: {signs: "+-"}}
  - {name: half, type: gain, params: {k: 0.5}}
  - {name: mem, type: memory, params: {x0: 4}}
  - {name: clock, type: clock}
  - {name: late, type: memory, params: {x0: -1}}
  - {name: plant, type: integrator}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y, late]}}
connections: [one -> sum.u1, half -> sum.u2, sum -> mem, mem -> half, sum -> plant, clock -> late,
              sum -> scope.u1, late -> scope.u2]
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t"), y = testing::column(ctx, "scope", "y"),
             late = testing::column(ctx, "scope", "late");
  ASSERT_EQ(y.size(), 11u);
  double want = 1 - 0.5 * 4;
  for (size_t k = 0; k < y.size(); ++k) {
    EXPECT_NEAR(y[k], want, 1e-15) << "step " << k;
    EXPECT_NEAR(late[k], k == 0 ? -1.0 : t[k] - 0.1, 1e-12) << "step " << k;
    want = 1 - 0.5 * want;
  }
}

// Under dopri5 every log row is a major step, and there may be others between rows: memory(clock) at a
// row is the time of the last major step before it, at or after the previous row.
TEST(MemoryBlock, UnderAVariableStepSolverHoldsTheLastAcceptedStep) {
  testing::TempDir dir;
  auto d = testing::load_text(dir, R"(name: mem_var
solver: {method: dopri5, t_end: 2.0, log_dt: 0.25, rtol: 1.0e-6}
blocks:
  - {name: clock, type: clock}
  - {name: late, type: memory}
  - {name: osc, type: sine, params: {frequency: 20}}
  - {name: plant, type: integrator}
  - {name: scope, type: scope, params: {file: y.csv, labels: [late, x]}}
connections: [clock -> late, osc -> plant, late -> scope.u1, plant -> scope.u2]
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t"), late = testing::column(ctx, "scope", "late");
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(late[0], 0);
  for (size_t i = 1; i < t.size(); ++i) {
    EXPECT_GE(late[i], t[i - 1] - 1e-12) << "row " << i;
    EXPECT_LT(late[i], t[i]) << "row " << i;
  }
  // A 20 rad/s sine needs several steps per 0.25 s row at rtol 1e-6: the held time is a step inside the row.
  EXPECT_GT(late.back(), t[t.size() - 2] + 1e-6);
}

}  // namespace
}  // namespace blocksim
