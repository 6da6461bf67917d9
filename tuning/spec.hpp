#pragma once
// The tune spec (`blocksim tune SPEC`, `blocksim sweep SPEC`): which diagram, which parameters to tune within
// which bounds, the objective (a weighted sum of scope metrics averaged over scenarios), the swarm settings,
// run overrides and the sweep. Loaded with FILE:LINE:COL errors like diagrams; unknown keys get "did you
// mean".
//
//   diagram: ismc.yaml                       # relative to the spec file
//   tunables: [{name: K, lower: 0.1, upper: 200, scale: log}, {name: ctrl.kp[2], lower: 0, upper: 50}]
//   objective:
//     terms: [{metric: mse, scope: joints, columns: [q1], ref: [q1_ref], weight: 1}]
//     scenarios: [{}, {set: {payload: 2.0}}]  # optional; default one scenario with nothing set
//     penalty: 1.0e6                          # optional; the value of a failed evaluation
//   pso: {particles: 20, iterations: 100, w: [0.9, 0.4], c1: 2, c2: 2, vmax: 0.2, seed: 1}
//   run: {t_end: 5, method: rk4, dt: 0.001, wall_budget_s: 2, early_stop: true}  # optional solver overrides
//   sweep: {grid: {payload: [0, 1, 2]}}      # or {samples: 100, seed: 1, ranges: {payload: [0, 5]}}
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scheduler/diagram_spec.hpp"
#include "scheduler/parameter_set.hpp"
#include "tuning/pso/options.hpp"
#include "util/input_error.hpp"

namespace blocksim::tuning {

// What a term measures on each of its columns (analysis/ defines them):
// error metrics against a reference (step_metrics.hpp, MATLAB stepinfo conventions) and torque metrics
// without one (torque_metrics.hpp).
enum class Metric {
  mse,                 // mean (ref - y)^2 over the logged samples
  iae,                 // integral |e| dt
  ise,                 // integral e^2 dt
  itae,                // integral (t - t_step) |e| dt
  overshoot,           // % of the step
  rise_time,           // s, 10 % -> 90 %; undefined if never reached
  settling_time,       // s, to stay within `band` of the final reference; undefined if not settled
  steady_state_error,  // mean |e| over the last 10 % of the horizon
  final_error,         // |e(t_end)|
  peak,                // max |y|
  chattering,          // share of the signal's power above cutoff_hz (0..1): the library's chattering index
  total_variation,     // sum |y_i - y_{i-1}| per second
  reversals,           // direction reversals of at least `threshold` per second (analysis/reversals.hpp)
  rms,                 // sqrt(mean y^2): effort of a torque
};
const char* to_string(Metric m);
std::optional<Metric> parse_metric(const std::string& s);
bool needs_reference(Metric m);
std::vector<std::string> metric_names();

struct Tunable {
  std::string name;  // diagram parameter, block.param or block.param[i]
  double lower = 0, upper = 0;
  bool log_scale = false;
  SourceLoc loc;  // the name's value
};

struct Reference {
  bool is_column = false;
  std::string column;  // a column of the same scope
  double value = 0;    // a constant reference
  SourceLoc loc;
};

struct Term {
  std::string name;  // `name:` or "<metric>_<scope>", made unique; column names in sweep.csv
  Metric metric = Metric::mse;
  std::string scope;  // scope block name or file stem
  std::vector<std::string> columns;
  std::vector<SourceLoc> column_locs;
  std::vector<Reference> refs;  // one per column (a single one given is repeated); empty for torque metrics
  double weight = 1.0;
  double band = 0.02;      // settling band (fraction of the step)
  double cutoff_hz = 5.0;  // chattering cut-off
  double threshold = 1.0;  // reversals: the swing that counts as a reversal (the signal's unit)
  SourceLoc loc, scope_loc;
};

struct Scenario {
  ParameterSet set;  // applied before the tunables
  SourceLoc loc;
};

struct RunOverrides {
  std::optional<double> t_end, dt, log_dt, rtol, atol, max_step;
  std::string method;
  std::map<std::string, SourceLoc> locs;
  SourceLoc loc;             // the run map
  double wall_budget_s = 0;  // > 0: a run longer than this fails (makes results depend on machine speed)
  // Stop a run once its objective is sure to be worse than the particle's best (changes no result, only the
  // time it takes; see tuning::Evaluator::evaluate_within).
  bool early_stop = true;
};

struct SweepAxis {
  std::string name;
  std::vector<double> values;  // grid: the values; samples: {lo, hi}
  SourceLoc loc;
};

struct Sweep {
  enum class Kind { none, grid, samples };
  Kind kind = Kind::none;
  std::vector<SweepAxis> axes;  // in file order
  std::size_t samples = 0;
  std::uint64_t seed = 1;
  SourceLoc loc;
};

struct Spec {
  std::string file;           // as given
  std::string diagram;        // resolved path (relative to the working directory)
  std::string diagram_given;  // as written (relative to the spec): what identifies it in checkpoints
  SourceLoc diagram_loc;
  std::vector<Tunable> tunables;
  std::vector<Term> terms;
  std::vector<Scenario> scenarios;  // never empty
  double penalty = 1e6;             // documented default: far above any sane objective, finite so ranks work
  pso::Options pso;                 // pso::Options::defaults(variant) with the spec's keys applied
  RunOverrides run;
  Sweep sweep;
  SourceLoc tunables_loc, pso_loc;
  // Everything above that shapes the objective, as one line of text (no pso settings: the checkpoint's own
  // spec lines hold those); with a hash of the diagram file it identifies the objective in checkpoints.
  std::string canonical;
};

// Throws InputError.
Spec load_spec(const std::string& path);

// What each command needs beyond the common part (InputError at the spec's first line otherwise).
void require_tunables(const Spec& spec);
void require_sweep(const Spec& spec);

// The diagram's solver with the spec's run overrides, validated (InputError at the override's location).
SolverSpec solver_for(const Spec& spec, const SolverSpec& diagram_solver);

}  // namespace blocksim::tuning
