// sample_time given by diagram parameters ($Ts, expressions): evaluated with the compiled parameters and
// again with each run's own (a sweep, a tuner), checked on the fixed-step grid after evaluation.
#include <gtest/gtest.h>

#include "scheduler/context.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::column;
using testing::TempDir;

// A discrete integrator of u = 1 at period $Ts, offset $Ts/2 (forward Euler: y(k) = k Ts at its hits,
// held between them), logged every 1 ms by rk4 at dt = 1 ms.
std::string counter(const std::string& sample_time, const std::string& method = "rk4") {
  return "name: counter\nsolver: {method: " + method + ", t_end: 0.1, dt: 0.001, log_dt: 0.001}\n" +
         R"(parameters: {Ts: 0.01, pair: [0.01, 0.02]}
blocks:
  - {name: one, type: constant, params: {value: 1}}
  - {name: acc, type: discrete_integrator, sample_time: )" +
         sample_time + R"(}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y]}}
connections: [one -> acc, acc -> scope]
)";
}

// The first time the logged output reaches `level` (within 1e-12).
double first_time_at(const std::vector<double>& t, const std::vector<double>& y, double level) {
  for (size_t i = 0; i < y.size(); ++i) {
    if (y[i] >= level - 1e-12) return t[i];
  }
  return -1;
}

TEST(SampleTimeParam, PeriodAndOffsetFromParameters) {
  TempDir dir;
  auto d = testing::load_text(dir, counter("[$Ts, $Ts / 2]"));
  EXPECT_DOUBLE_EQ(d->compiled(1).period, 0.01);
  EXPECT_DOUBLE_EQ(d->compiled(1).offset, 0.005);
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = column(ctx, "scope", "t"), y = column(ctx, "scope", "y");
  // Hits at 0.005, 0.015, …: the output after the k-th hit is k Ts (forward Euler), so it reaches 2 Ts at the
  // third hit, 0.025.
  EXPECT_NEAR(first_time_at(t, y, 0.02), 0.025, 1e-12);
}

TEST(SampleTimeParam, EachRunEvaluatesItsOwnParameters) {
  TempDir dir;
  auto d = testing::load_text(dir, counter("$Ts"));
  Context ctx(d, ParameterSet::from_set_args({"Ts=0.02"}));
  EXPECT_DOUBLE_EQ(ctx.slot(1).period, 0.02);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = column(ctx, "scope", "t"), y = column(ctx, "scope", "y");
  // Hits at 0, 0.02, 0.04: y = 2 Ts after the hit at 0.04.
  EXPECT_NEAR(first_time_at(t, y, 0.04), 0.04, 1e-12);
  // The compiled diagram keeps its own value.
  EXPECT_DOUBLE_EQ(d->compiled(1).period, 0.01);
}

TEST(SampleTimeParam, TheGridIsCheckedAfterEvaluation) {
  TempDir dir;
  auto d = testing::load_text(dir, counter("$Ts"));
  Context ctx(d, ParameterSet::from_set_args({"Ts=0.0015"}));
  const std::string e = dir.relative(testing::error_text([&] { simulate(ctx, d->solver()); }));
  EXPECT_NE(e.find("d.yaml:6:57: error: block 'acc': sample time 0.0015 is not a multiple of the solver step "
                   "dt=0.001"),
            std::string::npos)
      << e;
  // A variable-step solver lands on any hit.
  auto v =
      testing::load_text(dir, counter("$Ts", "dopri5"), ParameterSet::from_set_args({"Ts=0.0015"}), "v.yaml");
  Context cv(v);
  EXPECT_TRUE(simulate(cv, v->solver()).ok);
}

TEST(SampleTimeParam, BadValuesNameTheValue) {
  TempDir dir;
  const auto error_of = [&](const std::string& st) {
    return dir.relative(testing::error_text([&] { testing::load_text(dir, counter(st)); }));
  };
  EXPECT_EQ(error_of("-$Ts"), "d.yaml:6:57: error: sample_time period must be > 0 (it is -0.01)");
  EXPECT_EQ(error_of("[$Ts, 2 * $Ts]"),
            "d.yaml:6:57: error: sample_time offset must be in [0, period) (it is 0.02)");
  EXPECT_EQ(error_of("$pair"), "d.yaml:6:57: error: sample_time period must be one number");
  EXPECT_EQ(error_of("$ts"),
            "d.yaml:6:57: error: unknown diagram parameter '$ts'\nd.yaml:6:57: note: did you mean "
            "'$Ts'?");
}

}  // namespace
}  // namespace blocksim
