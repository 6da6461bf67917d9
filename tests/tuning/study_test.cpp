// The study file's errors (FILE:LINE:COL, did you mean), the report's arithmetic (on-bound flags, ratios, ✓)
// and one whole quick study on a small diagram, checked against `blocksim metrics` on the same files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "analysis/reversals.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tuning/tune_helpers.hpp"
#include "tuning/evaluator.hpp"
#include "tuning/study/phases.hpp"
#include "tuning/study_report.hpp"
#include "tuning/study_run.hpp"
#include "tuning/study_spec.hpp"

namespace blocksim::tuning {
namespace {

using testing::csv_fields;
using testing::TempDir;
namespace fs = std::filesystem;

// A unit-ish mass (mass m) under PD control of a unit step; scopes resp.csv (x1, x1_ref) and force.csv (f1).
const char* kDiagram = R"(name: pd_mass
solver: {method: rk4, t_end: 4.0, dt: 0.005, log_dt: 0.01}
parameters: {kp: 4.0, kd: 1.0, m: 1.0}
blocks:
  - {name: ref, type: step, params: {time: 0.0, initial: 0.0, final: 1.0}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: p, type: gain, params: {k: $kp}}
  - {name: d, type: gain, params: {k: $kd}}
  - {name: u, type: sum, params: {signs: "+-"}}
  - {name: acc, type: gain, params: {k: "1/$m"}}
  - {name: vel, type: integrator, params: {x0: 0.0}}
  - {name: pos, type: integrator, params: {x0: 0.0}}
  - {name: resp, type: scope, params: {file: resp.csv, labels: [x1, x1_ref]}}
  - {name: force, type: scope, params: {file: force.csv, labels: [f1]}}
connections:
  - ref -> err.u1
  - pos -> err.u2
  - err -> p
  - p -> u.u1
  - vel -> d
  - d -> u.u2
  - u -> acc
  - acc -> vel
  - vel -> pos
  - pos -> resp.u1
  - ref -> resp.u2
  - u -> force
)";
const char* kTune = R"(diagram: pd.yaml
tunables:
  - {name: kp, lower: 1, upper: 25}
  - {name: kd, lower: 0.5, upper: 20, scale: log}
objective:
  terms: [{metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}]
pso: {particles: 6, iterations: 5, seed: 2}
)";
const char* kSweep = R"(diagram: pd.yaml
objective:
  terms:
    - {name: mse, metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}
    - {name: peak_force, metric: peak, scope: force, columns: [f1], weight: 0}
sweep: {grid: {m: [1, 2]}}
)";

const std::string kStudyBody =
    "controllers:\n"
    "  - {name: PD, id: pd, tune: tune.yaml, diagram: pd.yaml, sweep: sweep.yaml}\n"
    "signals:\n"
    "  position: {file: resp.csv, column: \"x{i}\", reference: \"x{i}_ref\"}\n"
    "  torque: {file: force.csv, column: \"f{i}\"}\n";

// A quick, quiet, one-thread run of `study` into DIR/out (what the run tests below have in common).
StudyArgs quick_run(const TempDir& dir, const std::string& study) {
  StudyArgs a;
  a.study = study;
  a.out = dir.file("out");
  a.quick = true;
  a.threads = 1;
  a.quiet = true;
  return a;
}

// Writes the files and a study; returns the formatted error of loading it with the folder removed, or "".
std::string error_of(const std::string& study) {
  TempDir dir;
  dir.write("pd.yaml", kDiagram);
  dir.write("tune.yaml", kTune);
  dir.write("sweep.yaml", kSweep);
  const std::string path = dir.write("s.yaml", study);
  return dir.relative(testing::error_text([&] { load_study(path); }));
}

TEST(StudySpec, GoodStudyIsAccepted) {
  EXPECT_EQ(error_of("study: s\nlinks: 1\n" + kStudyBody), "");
}

TEST(StudySpec, UnknownKeyWithSuggestion) {
  EXPECT_EQ(error_of("study: s\ncontrolers: []\n" + kStudyBody),
            "s.yaml:2:1: error: unknown key 'controlers' in a study file\n"
            "s.yaml:2:1: note: did you mean 'controllers'?");
  EXPECT_EQ(error_of(kStudyBody + "figures: {stpe: {}}\n"),
            "s.yaml:6:11: error: unknown key 'stpe' in figures\n"
            "s.yaml:6:11: note: did you mean 'step'?");
}

TEST(StudySpec, MissingFile) {
  EXPECT_EQ(
      error_of(
          "controllers:\n  - {name: PD, id: pd, tune: nothere.yaml, diagram: pd.yaml}\n"
          "signals: {position: {file: a.csv, column: x, reference: r}, torque: {file: f.csv, column: f}}\n"),
      "s.yaml:2:30: error: tune file 'nothere.yaml' not found (looked for nothere.yaml)");
}

TEST(StudySpec, BadLinks) {
  EXPECT_EQ(error_of("links: 0\n" + kStudyBody), "s.yaml:1:8: error: links must be between 1 and 6, got 0");
  EXPECT_EQ(error_of("links: two\n" + kStudyBody),
            "s.yaml:1:8: error: links must be a whole number, got 'two'");
  EXPECT_EQ(error_of("links: 2\ntorque_limit: [1]\n" + kStudyBody),
            "s.yaml:2:15: error: torque_limit has 1 values for 2 links (one per link)");
}

TEST(StudySpec, ControllerIdTwice) {
  EXPECT_EQ(
      error_of(
          "controllers:\n"
          "  - {name: PD, id: pd, tune: tune.yaml, diagram: pd.yaml}\n"
          "  - {name: PD2, id: pd, tune: tune.yaml, diagram: pd.yaml}\n"
          "signals: {position: {file: a.csv, column: x, reference: r}, torque: {file: f.csv, column: f}}\n"),
      "s.yaml:3:21: error: id 'pd' is used twice\n"
      "s.yaml:3:21: note: first used at s.yaml:2:20");
}

// One picture per quantity by default (a panel per link), errors and convergence on a log axis.
TEST(StudySpec, FigureDefaultsAndLogAxis) {
  TempDir dir;
  dir.write("pd.yaml", kDiagram);
  dir.write("tune.yaml", kTune);
  dir.write("sweep.yaml", kSweep);
  StudySpec s = load_study(dir.write("s.yaml", kStudyBody));
  EXPECT_EQ(s.step.file, "fig5_step.png");
  EXPECT_EQ(s.torque_fig.file, "fig6_torque.png");
  EXPECT_EQ(s.error_fig.file, "fig7_error.png");
  EXPECT_EQ(s.convergence.file, "fig8_convergence.png");
  EXPECT_FALSE(s.step.log_y);
  EXPECT_FALSE(s.torque_fig.log_y);
  EXPECT_TRUE(s.error_fig.log_y);
  EXPECT_TRUE(s.convergence.log_y);
  s = load_study(
      dir.write("s.yaml", kStudyBody + "figures: {torque: {logy: true}, convergence: {logy: false}}\n"));
  EXPECT_TRUE(s.torque_fig.log_y);
  EXPECT_FALSE(s.convergence.log_y);
  EXPECT_EQ(error_of(kStudyBody + "figures: {step: {logy: maybe}}\n"),
            "s.yaml:6:24: error: logy must be true or false");
}

TEST(StudySpec, UnknownControllerInAFigure) {
  EXPECT_EQ(error_of(kStudyBody + "figures: {torque: {controllers: [PDD]}}\n"),
            "s.yaml:6:34: error: no controller is named 'PDD'\n"
            "s.yaml:6:34: note: did you mean 'PD'?");
}

TEST(StudySpec, MissingSignals) {
  EXPECT_EQ(
      error_of("controllers:\n  - {name: PD, id: pd, tune: tune.yaml, diagram: pd.yaml}\n"),
      "s.yaml:1:1: error: the study has no 'signals' (where position and torque are in the scope files)");
}

TEST(StudySpec, Templates) {
  EXPECT_EQ(expand("q{i}_ref", 3), "q3_ref");
  EXPECT_EQ(expand("{id}_fk.yaml", 0, "pid"), "pid_fk.yaml");
  EXPECT_EQ(expand("{id}", 1), "{id}");
}

// ---- the report's arithmetic ----

TEST(StudySpec, TrackingNeedsADiagramAndTheErrorSignal) {
  const auto error = [](const std::string& tracking, bool with_error) {
    return error_of(kStudyBody + (with_error ? "  error: {file: resp.csv, column: \"x{i}\"}\n" : "") +
                    tracking);
  };
  EXPECT_EQ(error("tracking: {diagram: pd.yaml}\n", true), "");
  EXPECT_NE(error("tracking: {figure: false}\n", true).find("tracking needs 'diagram'"), std::string::npos);
  EXPECT_NE(error("tracking: {diagram: pd.yaml}\n", false).find("tracking needs signals.error"),
            std::string::npos);
  EXPECT_NE(
      error("tracking: {diagram: \"track_{id}.yaml\"}\n", true).find("diagram file 'track_pd.yaml' of PD"),
      std::string::npos);
  EXPECT_NE(error("tracking: {diagram: pd.yaml, figures: {}}\n", true).find("did you mean 'figure'"),
            std::string::npos);
}

TEST(StudyReport, OnBoundFlagAtExactlyOnePercent) {
  EXPECT_EQ(bound_flag({"k", 1.0, 0, 100, false}), -1);
  EXPECT_EQ(bound_flag({"k", 1.0001, 0, 100, false}), 0);
  EXPECT_EQ(bound_flag({"k", 99.0, 0, 100, false}), 1);
  EXPECT_EQ(bound_flag({"k", 98.999, 0, 100, false}), 0);
  EXPECT_EQ(bound_flag({"k", 0.0, 0, 100, false}), -1);
  EXPECT_EQ(bound_flag({"k", 50, 0, 100, false}), 0);
}

TEST(StudyReport, OnBoundFlagOnTheLogRange) {
  // [1, 10^4]: 1 % of the log range is 0.04 decades.
  EXPECT_EQ(bound_flag({"k", std::pow(10.0, 0.04), 1, 1e4, true}), -1);
  EXPECT_EQ(bound_flag({"k", std::pow(10.0, 0.0401), 1, 1e4, true}), 0);
  EXPECT_EQ(bound_flag({"k", std::pow(10.0, 3.96), 1, 1e4, true}), 1);
  EXPECT_EQ(bound_flag({"k", std::pow(10.0, 3.9599), 1, 1e4, true}), 0);
  // 2 is 0.01 % of the linear range from 1, but 7.5 % of the log range.
  EXPECT_EQ(bound_flag({"k", 2, 1, 1e4, false}), -1);
  EXPECT_EQ(bound_flag({"k", 2, 1, 1e4, true}), 0);
}

TEST(StudyReport, CheckMarkRule) {
  EXPECT_TRUE(at_least_as_good(1.0, 1.0));
  EXPECT_TRUE(at_least_as_good(0.5, 1.0));
  EXPECT_FALSE(at_least_as_good(1.5, 1.0));
  EXPECT_FALSE(at_least_as_good(std::nan(""), 1.0));
  EXPECT_TRUE(at_least_as_good(1.0, std::nan("")));
  EXPECT_TRUE(at_least_as_good(1.0, std::nullopt));
  EXPECT_EQ(fmt4(std::nan("")), "never");
  EXPECT_EQ(fmt4(0.000123456), "0.0001235");
}

StudyResults one_controller() {
  StudyResults r;
  r.title = "T";
  r.links = 1;
  EntryResult e;
  e.name = "PD";
  e.id = "pd";
  LinkResult l;
  l.overshoot_pct = 5, l.rise_time_s = 0.2, l.settling_time_s = std::nan(""), l.mse = 0.02,
  l.final_error = 0.001, l.peak_torque_nm = 200, l.chattering = 1.5;
  e.links.push_back(l);
  e.tune.parameters = {{"kp", 25, 1, 25, false}, {"kd", 3, 0.5, 20, true}};
  e.tune.objective = "1 × mse(resp: x1)";
  e.tune.best = 0.02;
  r.controllers.push_back(e);
  return r;
}

TEST(StudyReport, PaperColumnsByDefault) {
  const StudyResults r = one_controller();
  EXPECT_EQ(
      metrics_csv(r),
      "controller,link,overshoot_pct,rise_time_s,settling_time_s,mse,final_error,peak_torque_nm,chattering\n"
      "PD,1,5,0.2,nan,0.02,0.001,200,1.5\n");
}

TEST(StudyReport, TrackingTableBesideTheLimits) {
  StudyResults r = one_controller();
  r.has_tau_limit = true;
  r.controllers[0].tracking = {TrackingLink{0.0125, 0.04, 150, 186.4}};
  r.tracking_figures = {"tracking_error.png"};
  const std::string md = study_report(r);
  EXPECT_NE(
      md.find("## Tracking a smooth reference\n\n| controller | link | RMS error (rad) | peak error (rad) | "
              "peak torque (N m) | limit (N m) |\n|---|---:|---:|---:|---:|---:|\n"
              "| PD | 1 | 0.0125 | 0.04 | 150 | 186.4 |\n\n![](tracking_error.png)\n"),
      std::string::npos)
      << md;
  r.controllers[0].tracking.clear();
  EXPECT_EQ(study_report(r).find("Tracking"), std::string::npos);
}

TEST(StudyReport, RatioColumnsAndRows) {
  StudyResults r = one_controller();
  r.has_tau_limit = r.has_lower_bound = r.has_open_loop = true;
  r.open_loop_name = "open loop";
  r.lower_bounds = {LinkBound{}};
  r.lower_bounds[0].lower = 0.01, r.lower_bounds[0].primal = 0.012;
  auto& l = r.controllers[0].links[0];
  l.tau_limit_nm = 100, l.mse_lower_bound = 0.01, l.mse_open_loop_best = 0.04;
  EXPECT_EQ(
      metrics_csv(r),
      "controller,link,overshoot_pct,rise_time_s,settling_time_s,mse,final_error,peak_torque_nm,tau_limit_nm,"
      "chattering,mse_lower_bound,mse_open_loop_best\n"
      "PD,1,5,0.2,nan,0.02,0.001,200,100,1.5,0.01,0.04\n");
  const std::string md = study_report(r);
  EXPECT_NE(md.find("| MSE / lower bound | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| MSE / best open loop | 0.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Peak torque (N m; the drive's limit 100) | 200 (2× limit) |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("Lower bound on the MSE of link 1: 0.01 (the relaxation's best trajectory: 0.012;"),
            std::string::npos)
      << md;
}

TEST(StudyReport, TheBoundCoversOnlyRunsInsideItsBox) {
  StudyResults r = one_controller();
  r.has_lower_bound = true;
  LinkBound b;
  b.lower = 0.01, b.primal = 0.012, b.a_max = 80;
  b.box_q_lo = -0.3, b.box_q_hi = 1.5, b.box_qd_max = 12;
  b.run_q_min = 0, b.run_q_max = 1.2, b.run_rate_max = 6;
  r.lower_bounds = {b};
  r.controllers[0].links[0].mse_lower_bound = 0.01;
  EXPECT_NE(study_report(r).find(
                "a_max = 80 rad/s², the most the drives give over q in [-0.3, 1.5] rad, |q'| <= 12 "
                "rad/s). Every run here stays inside that box (q in [0, 1.2] rad, |q'| up to 6 rad/s)"),
            std::string::npos);
  // A rate above the box's, or an angle outside it, is flagged: the relaxation says nothing about that run.
  r.lower_bounds[0].run_rate_max = 12.5;
  EXPECT_NE(study_report(r).find("⚠ A run here leaves that box"), std::string::npos);
  r.lower_bounds[0].run_rate_max = 6, r.lower_bounds[0].run_q_min = -0.31;
  EXPECT_NE(study_report(r).find("⚠ A run here leaves that box"), std::string::npos);
}

TEST(StudyReport, ReferenceColumnsAndCheckMarks) {
  StudyResults r = one_controller();
  r.has_reference = true;
  r.reference_label = "paper";
  r.reference_tables = {"Table 2"};
  r.reference[{"PD", 1}] = {
      {"overshoot_pct", 4}, {"rise_time_s", 0.2}, {"settling_time_s", 3}, {"mse", 0.03}};
  const std::string md = study_report(r);
  EXPECT_NE(md.find("## Link 1 (paper Table 2)"), std::string::npos) << md;
  EXPECT_NE(md.find("| criterion | PD paper | PD ours |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Overshoot % | 4 | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Rise time (s) | 0.2 | 0.2 ✓ |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Settling time (s) | 3 | never |"), std::string::npos) << md;
  EXPECT_NE(md.find("| MSE | 0.03 | 0.02 ✓ |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Final error (rad) | – | 0.001 ✓ |"), std::string::npos) << md;
  EXPECT_NE(md.find("- **PD**: link 1 Overshoot % (5 vs 4); link 1 Settling time (s) (never vs 3);"),
            std::string::npos)
      << md;
  // kp = 25 is its upper bound; kd = 3 is inside [0.5, 20].
  EXPECT_NE(md.find("| `kp` | 25 | 1 | 25 | linear | ⚠ upper |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `kd` | 3 | 0.5 | 20 | log |  |"), std::string::npos) << md;
}

TEST(StudyReport, ReferenceTableErrors) {
  TempDir dir;
  const std::string bad = dir.write("r.csv", "controller,link,mse\nPD,1,x\n");
  try {
    read_reference_csv(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_EQ(e.loc().col, 6);
  }
  const auto ok = read_reference_csv(dir.write("ok.csv", "controller,link,mse\nPD,1,0.5\nPD,6,0.25\n"));
  EXPECT_EQ(ok.at({"PD", 1}).at("mse"), 0.5);
  EXPECT_EQ(ok.at({"PD", 6}).at("mse"), 0.25);
  // A link is a study's: 1 to 6. Beyond int (1e300, inf) the cast to int would be undefined.
  for (const char* link : {"0", "1.5", "7", "1e300", "inf", "-inf", "nan", ""}) {
    const std::string file = dir.write("link.csv", std::string("controller,link,mse\nPD,") + link + ",1\n");
    try {
      read_reference_csv(file);
      ADD_FAILURE() << "link " << link << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "link must be a whole number from 1 to 6") << link;
      EXPECT_EQ(e.loc().line, 2) << link;
      EXPECT_EQ(e.loc().col, 4) << link;
    }
  }
}

// A sweep.csv as the study reads it back (read_sweep_csv): its errors are FILE:LINE:COL like every reader's.
// An empty file was a plain runtime error ("FILE: empty sweep.csv"), with no location, which the fuzzer
// counts as a defect.
TEST(StudyReport, SweepTableErrors) {
  TempDir dir;
  dir.write("pd.yaml", kDiagram);
  const Spec spec = load_spec(dir.write("s.yaml", R"(diagram: pd.yaml
objective: {terms: [{name: mse, metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}]}
sweep: {grid: {m: [1, 2], kd: [0.5, 1]}}
)"));
  const auto error = [&](const std::string& text) {
    const std::string file = dir.write("sweep.csv", text);
    return testing::error_text([&] { read_sweep_csv(file, spec); });
  };
  const std::string f = dir.file("sweep.csv");
  EXPECT_EQ(error(""), f + ":1:1: error: sweep.csv is empty: no header line\n" + f +
                           ":1:1: note: it is written by `blocksim sweep`; run the sweep again");
  EXPECT_EQ(
      error("run,m,mse,total,status,error\n"),
      f + ":1:1: error: the header has no column 'kd'\n" + f +
          ":1:1: note: a sweep.csv of this spec has the columns run, its axes, its terms, total, status, "
          "error");
  EXPECT_EQ(error("run,m,kd,mse,total,status,error\n1,1,0.5,0.2,0.2,ok,\n2,2,x,0.3,0.3,ok,\n"),
            f + ":3:5: error: 'x' is not a number (column 'kd')");
  // An error message with line breaks is one quoted cell (csv_cell), not several rows; empty cells are NaN.
  const SweepTable t = read_sweep_csv(
      dir.write("sweep.csv",
                "run,m,kd,mse,total,status,error\r\n1,1,0.5,,nan,failed,\"a\nb, \"\"c\"\"\"\r\n"
                "\n2,2,1,0.25,0.25,ok,\n"),
      spec);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].axes, (std::vector<double>{1, 0.5}));
  EXPECT_TRUE(std::isnan(t.rows[0].terms.at("mse")));
  EXPECT_EQ(t.rows[0].status, "failed");
  EXPECT_EQ(t.rows[1].terms.at("mse"), 0.25);
  EXPECT_EQ(t.rows[1].status, "ok");
}

// ---- one whole study ----

TEST(Study, QuickStudyWritesEveryOutputAndAgreesWithBlocksimMetrics) {
  TempDir dir;
  dir.write("pd.yaml", kDiagram);
  dir.write("tune.yaml", kTune);
  dir.write("sweep.yaml", kSweep);
  dir.write("ref.csv", "controller,link,overshoot_pct,mse\nPD,1,100,1\n");
  const std::string study =
      dir.write("s.yaml",
                "study: small\ntitle: A small study\nsetup: The set-up.\nlinks: 1\n"
                "reference: ref.csv\n" +
                    kStudyBody +
                    "figures: {error: off, diagrams: [{diagram: pd.yaml, file: pd.dot}]}\n"
                    "quick: {particles: 3, iterations: 2}\n"
                    "notes: {end: The end note.}\n");
  const StudyArgs a = quick_run(dir, study);
  std::ostringstream out, err;
  const StudyOutcome oc = run_study(a, out, err);
  const fs::path o(a.out);
  for (const char* f :
       {"metrics.csv", "report.md", "tune/pd/best.yaml", "tune/pd/convergence.csv", "runs/pd/resp.csv",
        "runs/pd/force.csv", "robust/pd/sweep.csv", "pd.dot", "tune_pd.txt"})
    EXPECT_TRUE(fs::exists(o / f)) << f;
  // The quick budget: 3 particles x 2 iterations.
  EXPECT_EQ(oc.results.controllers.at(0).tune.evaluations, 6u);

  const std::string metrics = testing::read_file((o / "metrics.csv").string());
  std::stringstream ms(metrics);
  std::string header, row;
  std::getline(ms, header), std::getline(ms, row);
  EXPECT_EQ(
      header,
      "controller,link,overshoot_pct,rise_time_s,settling_time_s,mse,final_error,peak_torque_nm,chattering");
  const auto ours = csv_fields(row);
  ASSERT_EQ(ours.size(), 9u) << row;
  EXPECT_EQ(ours[0], "PD");
  EXPECT_EQ(ours[1], "1");

  // `blocksim metrics` on the same files gives the same numbers, to the bit.
  const auto step = testing::run_blocksim({"metrics", (o / "runs/pd/resp.csv").string(), "--columns", "x1"});
  ASSERT_EQ(step.status, 0) << step.err;
  std::stringstream ss(step.out);
  std::string sh, sr;
  std::getline(ss, sh), std::getline(ss, sr);
  const auto names = csv_fields(sh), vals = csv_fields(sr);
  const auto cell = [&](const std::string& n) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return vals.at(k);
    return std::string("?");
  };
  EXPECT_EQ(ours[2], cell("overshoot_pct"));
  EXPECT_EQ(ours[3], cell("rise_time_s"));
  EXPECT_EQ(ours[4], cell("settling_time_s"));
  EXPECT_EQ(ours[5], cell("mse"));
  EXPECT_EQ(ours[6], cell("final_error"));
  const auto torque =
      testing::run_blocksim({"metrics", (o / "runs/pd/force.csv").string(), "--torque", "f1"});
  ASSERT_EQ(torque.status, 0) << torque.err;
  std::stringstream ts(torque.out);
  std::getline(ts, sh), std::getline(ts, sr);
  const auto tn = csv_fields(sh), tv = csv_fields(sr);
  for (std::size_t k = 0; k < tn.size(); ++k)
    if (tn[k] == "peak_abs") {
      EXPECT_EQ(ours[7], tv.at(k));
    }

  const std::string report = testing::read_file((o / "report.md").string());
  for (const char* part :
       {"# A small study", "The set-up.", "| criterion | PD reference | PD ours |", "## Tuned parameters",
        "| `kp` |", "## Robustness", "| m |", "The end note.", "[pd.dot](pd.dot)"})
    EXPECT_NE(report.find(part), std::string::npos) << part << "\n" << report;
  EXPECT_NE(report.find("Short-budget run"), std::string::npos);
}

// A figure file with {i} is one picture per link; without, one picture with a panel per link. The report
// shows each, one per row.
TEST(Study, FiguresPerQuantityOrPerLink) {
  if (!testing::have_command("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  TempDir dir;
  dir.write("pd.yaml", kDiagram);
  dir.write("tune.yaml", kTune);
  dir.write("sweep.yaml", kSweep);
  const std::string study =
      dir.write("s.yaml", "study: small\nlinks: 1\n" + kStudyBody +
                              "torque_limit: [3]\nfigures: {error: off, step: {file: \"step_link{i}.png\"}}\n"
                              "quick: {particles: 3, iterations: 2}\n");
  const StudyArgs a = quick_run(dir, study);
  std::ostringstream out, err;
  run_study(a, out, err);
  EXPECT_EQ(err.str(), "");
  const fs::path o(a.out);
  for (const char* f : {"step_link1.png", "fig6_torque.png", "fig8_convergence.png"})
    EXPECT_EQ(testing::read_file((o / f).string()).substr(0, 8), "\x89PNG\r\n\x1a\n") << f;
  EXPECT_FALSE(fs::exists(o / "fig5_step.png"));
  EXPECT_FALSE(fs::exists(o / "fig7_error.png"));
  const std::string report = testing::read_file((o / "report.md").string());
  EXPECT_NE(report.find("![](step_link1.png)\n\n![](fig8_convergence.png)\n\n![](fig6_torque.png)\n"),
            std::string::npos)
      << report;
}

TEST(Study, OnlyNamesAKnownId) {
  TempDir dir;
  dir.write("pd.yaml", kDiagram);
  dir.write("tune.yaml", kTune);
  dir.write("sweep.yaml", kSweep);
  StudyArgs a;
  a.study = dir.write("s.yaml", kStudyBody);
  a.out = dir.file("out");
  a.only = {"pdd"};
  std::ostringstream out, err;
  EXPECT_EQ(testing::error_text([&] { run_study(a, out, err); }),
            "<command line>: error: --only: the study has no controller or yardstick 'pdd'\n"
            "<command line>: note: did you mean 'pd'?");
}

}  // namespace
}  // namespace blocksim::tuning

namespace blocksim::tuning {
namespace {

// The tune objective's `reversals` and `rms` are the analysis functions on the run's own column.
TEST(StudyObjective, ReversalsAndRmsTerms) {
  TempDir dir;
  dir.write("pd.yaml", kDiagram);
  const std::string spec =
      dir.write("s.yaml",
                "diagram: pd.yaml\n"
                "objective:\n"
                "  terms:\n"
                "    - {metric: reversals, scope: force, columns: [f1], threshold: 0.01, weight: 1}\n"
                "    - {metric: rms, scope: force, columns: [f1], weight: 0}\n");
  const Spec s = load_spec(spec);
  Evaluator ev(Diagram::load(s.diagram), s, 1);
  const PointResult p = ev.evaluate_one({});
  ASSERT_TRUE(p.ok) << p.error;
  RunResult run;
  const auto ctx = ev.run_scenario({}, 0, run);
  ASSERT_TRUE(run.ok);
  const ScopeLog& log = *ctx->log("force");
  std::vector<double> t, f;
  for (std::size_t r = 0; r < log.rows(); ++r) t.push_back(log.at(r, 0)), f.push_back(log.at(r, 1));
  EXPECT_EQ(p.terms[0], analysis::reversals_per_s(t, f, 0.01));
  EXPECT_GT(p.terms[0], 0.0);  // kp 4, kd 1: an underdamped response, its force swings
  EXPECT_EQ(p.terms[1], analysis::root_mean_square(f));
  // threshold belongs to reversals only.
  dir.write("bad.yaml",
            "diagram: pd.yaml\nobjective:\n  terms:\n    - {metric: rms, scope: force, columns: [f1], "
            "threshold: 1}\n");
  try {
    load_spec(dir.file("bad.yaml"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "'threshold' applies to metric reversals only");
    EXPECT_EQ(e.loc().line, 4);
  }
}

}  // namespace
}  // namespace blocksim::tuning
