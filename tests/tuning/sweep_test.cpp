// The sweep: grid rows in Cartesian order with values equal to direct Context runs, seeded Monte-Carlo
// samples that are reproducible and inside their ranges, fixed parameters from --params.
#include "tuning/sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "analysis/step_metrics.hpp"
#include "scheduler/context.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/run_helpers.hpp"
#include "tests/tuning/tune_helpers.hpp"

namespace blocksim::tuning {
namespace {

using testing::csv_column;
using testing::read_file;
using testing::TempDir;

SweepOutcome sweep_quietly(const std::string& spec, const std::string& out, unsigned threads,
                           const std::string& params = "") {
  std::ostringstream o, e;
  return run_sweep({.spec = spec, .out = out, .params_file = params, .threads = threads, .quiet = true}, o,
                   e);
}

const std::string kObjective =
    "objective:\n  terms:\n"
    "    - {metric: ise, scope: scope, columns: [x], ref: [r]}\n"
    "    - {metric: overshoot, scope: scope, columns: [x], ref: [r], name: os}\n";

// ISE and overshoot of x computed straight from a Context run, without the tuner.
std::pair<double, double> direct(const std::shared_ptr<const Diagram>& d, double kp, double kd) {
  ParameterSet set;
  set.set("kp", kp);
  set.set("kd", kd);
  Context ctx(d, set);
  EXPECT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t"), x = testing::column(ctx, "scope", "x"),
             r = testing::column(ctx, "scope", "r");
  const analysis::StepMetrics m = analysis::step_metrics(t, x, r);
  return {m.ise, m.overshoot_pct};
}

TEST(Sweep, GridRowsAreTheCartesianProductWithDirectRunValues) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const std::string spec =
      dir.write("s.yaml", "diagram: pd.yaml\n" + kObjective + "sweep: {grid: {kp: [1, 4, 9], kd: [1, 2]}}\n");
  const SweepOutcome oc = sweep_quietly(spec, dir.file("out"), 2);
  EXPECT_EQ(oc.runs, 6u);
  EXPECT_EQ(oc.failed, 0u);
  const std::string csv = dir.file("out/sweep.csv");
  EXPECT_EQ(read_file(csv).substr(0, read_file(csv).find('\n')), "run,kp,kd,ise_scope,os,total,status,error");
  const auto kp = csv_column(csv, "kp"), kd = csv_column(csv, "kd"), ise = csv_column(csv, "ise_scope"),
             os = csv_column(csv, "os"), total = csv_column(csv, "total");
  EXPECT_EQ(kp, (std::vector<double>{1, 1, 4, 4, 9, 9}));  // first axis slowest
  EXPECT_EQ(kd, (std::vector<double>{1, 2, 1, 2, 1, 2}));
  const auto d = Diagram::load(dir.file("pd.yaml"));
  for (std::size_t i = 0; i < kp.size(); ++i) {
    const auto [ise_direct, os_direct] = direct(d, kp[i], kd[i]);
    EXPECT_EQ(ise[i], ise_direct) << i;  // shortest round-trip CSV: the very same double
    EXPECT_EQ(os[i], os_direct) << i;
    EXPECT_EQ(total[i], ise_direct + os_direct) << i;
    EXPECT_NEAR(ise[i], testing::pd_ise(kp[i], kd[i]), 1e-4);  // and the closed form
  }
}

TEST(Sweep, MonteCarloSamplesAreSeededAndInsideTheirRanges) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const std::string spec =
      dir.write("s.yaml", "diagram: pd.yaml\n" + kObjective +
                              "sweep: {samples: 7, seed: 11, ranges: {kp: [2, 3], kd: [1, 1]}}\n");
  sweep_quietly(spec, dir.file("a"), 1);
  sweep_quietly(spec, dir.file("b"), 2);
  EXPECT_EQ(read_file(dir.file("a/sweep.csv")), read_file(dir.file("b/sweep.csv")));
  const auto kp = csv_column(dir.file("a/sweep.csv"), "kp"), kd = csv_column(dir.file("a/sweep.csv"), "kd");
  ASSERT_EQ(kp.size(), 7u);
  EXPECT_EQ(std::set<double>(kp.begin(), kp.end()).size(), 7u);
  for (std::size_t i = 0; i < kp.size(); ++i) {
    EXPECT_GE(kp[i], 2.0);
    EXPECT_LT(kp[i], 3.0);
    EXPECT_EQ(kd[i], 1.0);  // a range of zero width gives its value
  }
  // Another seed, other samples.
  dir.write("s.yaml", "diagram: pd.yaml\n" + kObjective +
                          "sweep: {samples: 7, seed: 12, ranges: {kp: [2, 3], kd: [1, 1]}}\n");
  sweep_quietly(spec, dir.file("c"), 1);
  EXPECT_NE(csv_column(dir.file("c/sweep.csv"), "kp"), kp);
}

TEST(Sweep, FixedParametersComeFromAParamsFile) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const std::string best = dir.write("best.yaml", "kd: 3\n");
  const std::string spec =
      dir.write("s.yaml", "diagram: pd.yaml\n" + kObjective + "sweep: {grid: {kp: [9]}}\n");
  sweep_quietly(spec, dir.file("out"), 1, best);
  EXPECT_NEAR(csv_column(dir.file("out/sweep.csv"), "ise_scope")[0], testing::pd_ise(9, 3), 1e-4);
}

TEST(Sweep, FailedAndUndefinedRunsAreRowsWithTheirReason) {
  // x' = a x + 1 against a step to 1: a = -2 tends to 0.5 and never reaches 90 % (undefined rise time);
  // a = 0.1 gives x = 10 (e^{0.1 t} - 1), rising from 0.1 to 0.9 in 10 ln(1.09 / 1.01) s; a = 300 overflows.
  TempDir dir;
  dir.write("d.yaml", testing::unstable_diagram());
  const std::string spec =
      dir.write("s.yaml",
                "diagram: d.yaml\n"
                "objective:\n  terms: [{metric: rise_time, scope: scope, columns: [x], ref: 1}]\n"
                "sweep: {grid: {a: [-2, 0.1, 300]}}\n");
  const SweepOutcome oc = sweep_quietly(spec, dir.file("out"), 2);
  EXPECT_EQ(oc.runs, 3u);
  EXPECT_EQ(oc.failed, 1u);
  EXPECT_EQ(oc.undefined, 1u);
  std::istringstream lines(read_file(dir.file("out/sweep.csv")));
  std::string header, r1, r2, r3;
  std::getline(lines, header);
  std::getline(lines, r1);
  std::getline(lines, r2);
  std::getline(lines, r3);
  EXPECT_EQ(r1, "1,-2,nan,nan,undefined,rise_time of scope.x is nan (never reached 90 % of the step)");
  EXPECT_NE(r2.find(",ok,"), std::string::npos) << r2;
  EXPECT_NEAR(csv_column(dir.file("out/sweep.csv"), "total")[1], 10 * std::log(1.09 / 1.01), 1e-3);
  EXPECT_EQ(r3.rfind("3,300,nan,nan,failed,", 0), 0u) << r3;
  EXPECT_NE(r3.find("past solver.max_magnitude"), std::string::npos) << r3;
}

TEST(Sweep, NeedsASweepSection) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const std::string spec = dir.write("s.yaml", "diagram: pd.yaml\n" + kObjective);
  try {
    sweep_quietly(spec, dir.file("out"), 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "the spec has no 'sweep' (grid: {name: [values]} or samples/seed/ranges)");
  }
}

TEST(Sweep, UnknownSweptNameAtItsPlace) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const std::string spec =
      dir.write("s.yaml", "diagram: pd.yaml\n" + kObjective + "sweep: {grid: {kx: [1]}}\n");
  try {
    sweep_quietly(spec, dir.file("out"), 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 6);
    EXPECT_EQ(std::string(e.what()), "diagram 'pd_mass' has no parameter 'kx'");
  }
}

}  // namespace
}  // namespace blocksim::tuning
