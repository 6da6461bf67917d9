// Each phase of a study (tuning/study/phases.hpp) on its own, on a state made by hand: a small study spec in
// a temporary folder, run files written by hand where the phase only reads them, and what the phase adds
// checked against hand calculations and the closed forms of a first-order loop.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "tests/support/run_blocksim.hpp"
#include "tests/support/temp_dir.hpp"
#include "tuning/physical_limit.hpp"
#include "tuning/study/phases.hpp"
#include "util/csv_table.hpp"

namespace blocksim::tuning {
namespace {

using testing::TempDir;
namespace fs = std::filesystem;

// x' = g k (r - x), r a unit step at t = 0, x(0) = 0: x = 1 - e^(-a t) with a = g k, and the force
// u = k (r - x) = k e^(-a t). Logged every 0.01 s over 2 s: samples t_j = j h, j = 0..200.
const char* kFirstOrder = R"(name: first_order
solver: {method: rk4, t_end: 2.0, dt: 0.001, log_dt: 0.01}
parameters: {k: 1.0, g: 1.0}
blocks:
  - {name: ref, type: step, params: {time: 0.0, initial: 0.0, final: 1.0}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: u, type: gain, params: {k: $k}}
  - {name: plant, type: gain, params: {k: $g}}
  - {name: pos, type: integrator, params: {x0: 0.0}}
  - {name: resp, type: scope, params: {file: resp.csv, labels: [x1, x1_ref]}}
  - {name: force, type: scope, params: {file: force.csv, labels: [f1]}}
connections:
  - ref -> err.u1
  - pos -> err.u2
  - err -> u
  - u -> plant
  - plant -> pos
  - pos -> resp.u1
  - ref -> resp.u2
  - u -> force
)";
const char* kTune = R"(diagram: fo.yaml
tunables: [{name: k, lower: 0.5, upper: 8}]
objective: {terms: [{metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}]}
pso: {particles: 6, iterations: 5, seed: 2}
)";
const char* kSweep = R"(diagram: fo.yaml
objective:
  terms:
    - {name: mse, metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}
    - {name: peak_force, metric: peak, scope: force, columns: [f1], weight: 0}
sweep: {grid: {g: [1, 2]}}
)";
const std::string kSignals =
    "signals:\n"
    "  position: {file: resp.csv, column: \"x{i}\", reference: \"x{i}_ref\"}\n"
    "  torque: {file: force.csv, column: \"f{i}\"}\n";
const std::string kOneController =
    "controllers: [{name: FO, id: fo, tune: tune.yaml, diagram: fo.yaml, sweep: sweep.yaml}]\n";

// The sampled MSE of e = e^(-a t) over t_j = j h, j = 0..n: a geometric sum.
double first_order_mse(double a, double h = 0.01, int n = 200) {
  const double q = std::exp(-2 * a * h);
  return (1 - std::pow(q, n + 1)) / (1 - q) / (n + 1);
}

// A study folder with the loop, its tune and sweep specs and the study file `body`.
struct Folder {
  TempDir dir;
  std::ostringstream err;
  explicit Folder(const std::string& body) {
    dir.write("fo.yaml", kFirstOrder);
    dir.write("tune.yaml", kTune);
    dir.write("sweep.yaml", kSweep);
    dir.write("s.yaml", "study: s\n" + body);
  }
  // A state as open_study leaves it (quick budget 3 × 2, one thread, quiet), writing into DIR/out.
  std::unique_ptr<StudyState> state(std::vector<std::string> only = {}, bool quiet = true) {
    StudyArgs a;
    a.study = dir.file("s.yaml");
    a.out = dir.file("out");
    a.quick = true;
    a.threads = 1;
    a.quiet = quiet;
    a.only = std::move(only);
    auto s = std::make_unique<StudyState>(a, load_study(a.study), err);
    open_study(*s);
    return s;
  }
};

const StudyEntry& controller(const StudyState& s) {
  return *s.controllers.at(0);
}

TEST(StudyOpen, KeepsTheOnlyEntriesAndReadsTheReference) {
  Folder f(
      "title: T\nlinks: 1\nreference: {file: ref.csv, label: book}\ntorque_limit: [3]\n"
      "controllers:\n"
      "  - {name: A, id: a, tune: tune.yaml, diagram: fo.yaml}\n"
      "  - {name: B, id: b, tune: tune.yaml, diagram: fo.yaml}\n"
      "yardsticks: [{name: Y, id: y, tune: tune.yaml, diagram: fo.yaml}]\n" +
      kSignals);
  f.dir.write("ref.csv", "controller,link,mse\nB,1,0.25\n");
  const auto s = f.state({"b", "y"});
  ASSERT_EQ(s->controllers.size(), 1u);
  EXPECT_EQ(s->controllers[0]->id, "b");
  ASSERT_EQ(s->yardsticks.size(), 1u);
  EXPECT_TRUE(fs::is_directory(f.dir.file("out")));
  EXPECT_EQ(s->oc.out_dir, f.dir.file("out"));
  const StudyResults& r = s->oc.results;
  EXPECT_EQ(r.title, "T");
  EXPECT_TRUE(r.quick);
  EXPECT_TRUE(r.has_tau_limit);
  EXPECT_TRUE(r.has_reference);
  EXPECT_EQ(r.reference_label, "book");
  EXPECT_EQ(r.reference.at({"B", 1}).at("mse"), 0.25);
  EXPECT_THROW(f.state({"y"}), InputError);  // no controller left
}

TEST(StudyTune, RecordsTheBudgetTheBoundsAndTheBestMse) {
  Folder f(kOneController + kSignals + "quick: {particles: 3, iterations: 2}\n");
  const auto s = f.state();
  tune_entry(*s, controller(*s));
  const TuneSummary& t = s->entries.at("fo").tune;
  EXPECT_EQ(t.evaluations, 6u);  // the quick budget, 3 particles × 2 iterations
  EXPECT_EQ(t.iterations, 2u);
  EXPECT_EQ(t.failures, 0u);
  EXPECT_EQ(t.objective, "1 × mse(resp: x1)");
  ASSERT_EQ(t.parameters.size(), 1u);
  const TunedParameter& k = t.parameters[0];
  EXPECT_EQ(k.name, "k");
  EXPECT_EQ(k.lower, 0.5);
  EXPECT_EQ(k.upper, 8);
  EXPECT_FALSE(k.log_scale);
  ASSERT_GE(k.value, 0.5);
  ASSERT_LE(k.value, 8);
  // The best value is the closed-form MSE of the loop at the best k (rk4 at 1 ms is exact to ~1e-12 here).
  EXPECT_NEAR(t.best, first_order_mse(k.value), 1e-9);
  EXPECT_TRUE(fs::exists(f.dir.file("out/tune_fo.txt")));
  EXPECT_TRUE(fs::exists(f.dir.file("out/tune/fo/best.yaml")));
}

TEST(StudyTune, RunsTheDiagramWithTheTunedParameters) {
  Folder f(kOneController + kSignals);
  const auto s = f.state();
  f.dir.write("out/tune/fo/best.yaml", "k: 2\n");
  run_entry(*s, controller(*s));
  const Table t = read_csv_table(f.dir.file("out/runs/fo/resp.csv"));
  const auto x = t.column(*t.find("x1"));
  const auto time = t.time();
  for (std::size_t r = 0; r < t.rows; r += 50) EXPECT_NEAR(x[r], 1 - std::exp(-2 * time[r]), 1e-9) << time[r];
  EXPECT_TRUE(fs::exists(f.dir.file("out/runs/fo/force.csv")));
  EXPECT_EQ(objective_text(load_spec(f.dir.file("sweep.yaml"))), "1 × mse(resp: x1) + 0 × peak(force: f1)");
}

TEST(StudySweep, SweepsWithTheTunedParametersAndReadsTheTableBack) {
  Folder f(kOneController + kSignals);
  const auto s = f.state();
  f.dir.write("out/tune/fo/best.yaml", "k: 2\n");
  sweep_all(*s);
  ASSERT_TRUE(s->entries.at("fo").sweep);
  const SweepTable& t = *s->entries.at("fo").sweep;
  EXPECT_EQ(t.axes, std::vector<std::string>{"g"});
  EXPECT_EQ(t.terms, (std::vector<std::string>{"mse", "peak_force"}));
  ASSERT_EQ(t.rows.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    const double g = t.rows[r].axes.at(0);
    EXPECT_EQ(g, r + 1.0);
    EXPECT_EQ(t.rows[r].status, "ok");
    EXPECT_NEAR(t.rows[r].terms.at("mse"), first_order_mse(2 * g), 1e-9);  // a = g k
    EXPECT_EQ(t.rows[r].terms.at("peak_force"), 2);                        // u(0) = k
  }
}

// Run files written by hand: t = 0..4 s, x = 0, 0.5, 1, 1, 1 against 1; f = 0, 2, -1, 1, 0.
void write_runs(const TempDir& dir, const std::string& id) {
  dir.write("out/runs/" + id + "/resp.csv", "t,x1,x1_ref\n0,0,1\n1,0.5,1\n2,1,1\n3,1,1\n4,1,1\n");
  dir.write("out/runs/" + id + "/force.csv", "t,f1\n0,0\n1,2\n2,-1\n3,1\n4,0\n");
}

TEST(StudyBound, OpenLoopMseIsTheYardsticksOwn) {
  Folder f(kOneController + kSignals +
           "yardsticks: [{name: Open, id: ol, tune: tune.yaml, diagram: fo.yaml, role: open_loop}]\n");
  const auto s = f.state();
  write_runs(f.dir, "ol");
  bound_open_loop(*s);
  ASSERT_TRUE(s->open_loop);
  ASSERT_EQ(s->open_loop->size(), 1u);
  EXPECT_DOUBLE_EQ(s->open_loop->at(0), (1 + 0.25) / 5);  // errors 1, 0.5, 0, 0, 0
  EXPECT_TRUE(s->oc.results.has_open_loop);
  EXPECT_EQ(s->oc.results.open_loop_name, "Open");
}

TEST(StudyBound, LowerBoundOfAPointMassAndWhereTheRunsWent) {
  // One joint about the vertical axis, a point mass of 2 kg at 0.5 m, a 10 N m drive: a_max = 10 / (2 0.25).
  Folder f(kOneController + kSignals +
           "yardsticks: [{name: Y, id: y, tune: tune.yaml, diagram: fo.yaml}]\n"
           "lower_bound: {model: arm.yaml, step: 1, t_end: 0.5, dt: 0.01, q_lo: [-0.5], q_hi: [1.5], "
           "qd_max: [3], grid: 3}\n");
  f.dir.write("arm.yaml",
              "name: point\nconvention: standard\ngravity: [0, 0, -9.81]\nlinks:\n"
              "  - {a: 0.5, alpha: 0, d: 0, mass: 2, com: [0, 0, 0], inertia: [0, 0, 0, 0, 0, 0], "
              "tau_max: 10}\n");
  const auto s = f.state();
  write_runs(f.dir, "fo");
  f.dir.write("out/runs/y/resp.csv", "t,x1,x1_ref\n0,-0.25,1\n0.5,1.25,1\n");  // rate 3 rad/s
  bound_lower(*s);
  const StudyResults& r = s->oc.results;
  ASSERT_TRUE(r.has_lower_bound);
  ASSERT_EQ(r.lower_bounds.size(), 1u);
  const LinkBound& b = r.lower_bounds[0];
  EXPECT_NEAR(b.a_max, 20, 1e-9);
  const DoubleIntegratorBound db = double_integrator_mse_bound(1, b.a_max, 0.5, 0.01);
  EXPECT_EQ(b.lower, db.lower);
  EXPECT_EQ(b.primal, db.primal);
  EXPECT_EQ(b.box_q_lo, -0.5);
  EXPECT_EQ(b.box_q_hi, 1.5);
  EXPECT_EQ(b.box_qd_max, 3);
  EXPECT_EQ(b.run_q_min, -0.25);  // the yardstick's first sample
  EXPECT_EQ(b.run_q_max, 1.25);
  EXPECT_EQ(b.run_rate_max, 3);  // (1.25 + 0.25) / 0.5; the controller's fastest is 0.5 rad/s
  EXPECT_TRUE(b.runs_inside());
}

TEST(StudyMeasure, StepTorqueAndChatteringOfAHandMadeRun) {
  Folder f(kOneController + kSignals + "torque_limit: [3]\nchattering: {threshold: 1}\n");
  const auto s = f.state();
  write_runs(f.dir, "fo");
  s->oc.results.has_lower_bound = true;
  s->oc.results.lower_bounds = {LinkBound{}};
  s->oc.results.lower_bounds[0].lower = 0.125;
  s->open_loop = std::vector<double>{0.5};
  measure_links(*s, controller(*s));
  ASSERT_EQ(s->entries.at("fo").links.size(), 1u);
  const LinkResult& l = s->entries.at("fo").links[0];
  EXPECT_EQ(l.overshoot_pct, 0);
  EXPECT_NEAR(l.rise_time_s, 1.8 - 0.2, 1e-12);  // 10 % at t = 0.2, 90 % at t = 1.8 (linear in between)
  EXPECT_NEAR(l.settling_time_s, 1.96, 1e-12);   // the last exit of the 2 % band: 0.98 at t = 1.96
  EXPECT_DOUBLE_EQ(l.mse, 0.25);
  EXPECT_EQ(l.final_error, 0);
  EXPECT_EQ(l.peak_torque_nm, 2);
  // From 0: up to 2 (direction set), down to -1, up to 1, down to 0: three reversals of at least 1 in 4 s.
  EXPECT_EQ(l.chattering, 0.75);
  EXPECT_EQ(l.tau_limit_nm, 3);
  EXPECT_EQ(l.mse_lower_bound, 0.125);
  EXPECT_EQ(l.mse_open_loop_best, 0.5);
  EXPECT_EQ(testing::read_file(f.dir.file("out/runs/fo/chattering.csv")),
            "column,reversals_per_s\nf1,0.75\n");
  for (const char* file : {"joint_metrics.csv", "torque_metrics.csv"})
    EXPECT_TRUE(fs::exists(f.dir.file(std::string("out/runs/fo/") + file))) << file;
}

TEST(StudyMeasure, CartesianFromTheRunsOwnFile) {
  Folder f(kOneController + kSignals + "cartesian: {file: tool.csv, columns: [x], reference: [x_ref]}\n");
  const auto s = f.state();
  write_runs(f.dir, "fo");
  f.dir.write("out/runs/fo/tool.csv", "t,x,x_ref\n0,0,2\n1,1,2\n2,2,2\n3,2,2\n4,2,2\n");  // the run above × 2
  measure_all(*s);
  const StudyResults& r = s->oc.results;
  ASSERT_EQ(r.controllers.size(), 1u);
  ASSERT_EQ(r.controllers[0].cartesian.size(), 1u);
  const AxisResult& x = r.controllers[0].cartesian[0];
  EXPECT_EQ(x.axis, "x");
  EXPECT_NEAR(x.rise_time_s, 1.6, 1e-12);
  EXPECT_NEAR(x.settling_time_s, 1.96, 1e-12);
  EXPECT_DOUBLE_EQ(x.mse, (4 + 1) / 5.0);
  EXPECT_EQ(r.controllers[0].links.size(), 1u);
}

// The loop of kFirstOrder following the ramp r = t instead of the step: e = r - x obeys e' = 1 - a e from 0,
// so e = (1 - e^(-a t)) / a, and the force u = k e.
const char* kFirstOrderRamp = R"(name: first_order_ramp
solver: {method: rk4, t_end: 2.0, dt: 0.001, log_dt: 0.01}
parameters: {k: 1.0, g: 1.0}
blocks:
  - {name: ref, type: ramp, params: {slope: 1}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: u, type: gain, params: {k: $k}}
  - {name: plant, type: gain, params: {k: $g}}
  - {name: pos, type: integrator, params: {x0: 0.0}}
  - {name: force, type: scope, params: {file: force.csv, labels: [f1]}}
  - {name: error, type: scope, params: {file: err.csv, labels: [e1]}}
connections:
  - ref -> err.u1
  - pos -> err.u2
  - err -> u
  - u -> plant
  - plant -> pos
  - u -> force
  - err -> error
)";

TEST(StudyMeasure, TrackingRunsTheTrackingDiagramWithTheTunedParameters) {
  Folder f(kOneController + kSignals + "  error: {file: err.csv, column: \"e{i}\"}\ntorque_limit: [3]\n" +
           "tracking: {diagram: \"track_{id}.yaml\"}\n");
  f.dir.write("track_fo.yaml", kFirstOrderRamp);
  const auto s = f.state();
  s->oc.results.has_tau_limit = true;
  f.dir.write("out/tune/fo/best.yaml", "k: 2\n");
  measure_tracking(*s, controller(*s));
  ASSERT_EQ(s->entries.at("fo").tracking.size(), 1u);
  const TrackingLink& l = s->entries.at("fo").tracking[0];
  const double a = 2, h = 0.01;
  double sum_sq = 0;
  for (int j = 0; j <= 200; ++j) sum_sq += std::pow((1 - std::exp(-a * j * h)) / a, 2);
  EXPECT_NEAR(l.rms_error, std::sqrt(sum_sq / 201), 1e-9);
  EXPECT_NEAR(l.peak_error, (1 - std::exp(-a * 2)) / a, 1e-9);
  EXPECT_NEAR(l.peak_torque_nm, 2 * (1 - std::exp(-a * 2)) / a, 1e-9);
  EXPECT_EQ(l.tau_limit_nm, 3);
  EXPECT_TRUE(fs::exists(f.dir.file("out/runs/fo/tracking/err.csv")));
}

TEST(StudyFigures, NiceCeilingIsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(nice_ceiling(0), 0);
  EXPECT_EQ(nice_ceiling(-1), 0);
  EXPECT_EQ(nice_ceiling(0.7), 1);
  EXPECT_EQ(nice_ceiling(1), 1);
  EXPECT_EQ(nice_ceiling(1.2), 2);
  EXPECT_EQ(nice_ceiling(3), 5);
  EXPECT_EQ(nice_ceiling(6), 10);
  EXPECT_DOUBLE_EQ(nice_ceiling(0.031), 0.05);
}

TEST(StudyFigures, TheStepFigureAndTheDiagram) {
  Folder f(
      kOneController + kSignals +
      "figures: {torque: off, error: off, convergence: off, diagrams: [{diagram: fo.yaml, file: fo.dot}]}\n");
  const auto s = f.state();
  write_runs(f.dir, "fo");
  s->entries["fo"].links = {LinkResult{}};
  draw_figures(*s);
  const StudyResults& r = s->oc.results;
  ASSERT_EQ(r.diagram_links.size(), 1u);
  EXPECT_EQ(r.diagram_links[0].first, "fo.dot");
  EXPECT_NE(testing::read_file(f.dir.file("out/fo.dot")).find("digraph"), std::string::npos);
  if (!testing::have_command("gnuplot")) {
    EXPECT_TRUE(r.figures.empty());
    ASSERT_EQ(s->oc.warnings.size(), 1u);
    return;
  }
  EXPECT_TRUE(s->oc.warnings.empty());
  EXPECT_EQ(r.figures, std::vector<std::string>{"fig5_step.png"});
  EXPECT_EQ(testing::read_file(f.dir.file("out/fig5_step.png")).substr(0, 4), "\x89PNG");
}

TEST(StudyOutput, WritesTheTablesTheWarningsAndTheSummary) {
  Folder f(kOneController + kSignals);
  auto s = f.state();
  StudyResults& r = s->oc.results;
  EntryResult e;
  e.name = "FO", e.id = "fo";
  LinkResult l;
  l.mse = 0.25, l.peak_torque_nm = 2;
  e.links = {l};
  r.controllers = {e};
  r.tune_seconds = 1.25;
  s->oc.warnings = {"w"};
  std::ostringstream out;
  write_outputs(*s, out);
  EXPECT_EQ(testing::read_file(f.dir.file("out/metrics.csv")), metrics_csv(r));
  EXPECT_EQ(testing::read_file(f.dir.file("out/report.md")), study_report(r));
  EXPECT_GE(r.total_seconds, 0);
  EXPECT_EQ(f.err.str(), "warning: w\n");
  EXPECT_EQ(out.str(), "");  // quiet

  const StudyResults written = r;
  s = f.state({}, false);
  s->oc.results = written;
  write_outputs(*s, out);
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, metrics_csv(written).size()), metrics_csv(written));
  EXPECT_NE(text.find("\ntuning: 1.3 s, whole study: "), std::string::npos) << text;
  EXPECT_NE(
      text.find("wrote " + f.dir.file("out") + "/: metrics.csv, report.md, figures, tune/, runs/, robust/\n"),
      std::string::npos)
      << text;
}

}  // namespace
}  // namespace blocksim::tuning
