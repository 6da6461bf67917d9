// The study's tune and run phase: each entry tuned (tuner.hpp), then its diagram run with what the tuning
// found.
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/scope_writer.hpp"
#include "scheduler/simulator.hpp"
#include "tuning/output.hpp"
#include "tuning/study/phases.hpp"
#include "tuning/tuner.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

std::string objective_text(const Spec& spec) {
  std::string s;
  for (const auto& t : spec.terms) {
    if (!s.empty()) s += " + ";
    s += format_number(t.weight) + " × " + to_string(t.metric) + "(" + t.scope + ": ";
    for (std::size_t k = 0; k < t.columns.size(); ++k) s += (k ? ", " : "") + t.columns[k];
    s += ")";
  }
  if (spec.scenarios.size() > 1)
    s = "mean over " + std::to_string(spec.scenarios.size()) + " scenarios of " + s;
  return s;
}

void run_diagram(const std::string& diagram, const std::string& params, const std::string& dir,
                 std::ostream& err) {
  const auto d = Diagram::load(diagram, ParameterSet::from_file(params));
  for (const auto& w : d->warnings()) err << w << "\n";
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  write_scopes(ctx, dir, r.ok);
  if (!r.ok) throw std::runtime_error(diagram + " with " + params + ": " + r.message);
}

void tune_entry(StudyState& s, const StudyEntry& e) {
  const StudyArgs& a = s.args;
  if (!a.quiet) s.err << "== tuning " << e.name << " (" << e.tune << ")\n";
  TuneArgs t;
  t.spec = e.tune;
  t.out = (s.dir / "tune" / e.id).string();
  if (a.quick) t.particles = s.spec.quick_particles, t.iterations = s.spec.quick_iterations;
  t.threads = a.threads;
  t.terminal = a.terminal;
  t.quiet = a.quiet;
  std::ostringstream summary;
  const auto t0 = StudyClock::now();
  const TuneOutcome to = run_tune(t, summary, s.err);
  EntryResult r;
  r.name = e.name;
  r.id = e.id;
  r.tune.seconds = seconds_since(t0);
  write_file_atomic((s.dir / ("tune_" + e.id + ".txt")).string(), summary.str());
  const Spec ts = load_spec(e.tune);
  for (std::size_t k = 0; k < ts.tunables.size(); ++k)
    r.tune.parameters.push_back({ts.tunables[k].name, to.result.best_position[k], ts.tunables[k].lower,
                                 ts.tunables[k].upper, ts.tunables[k].log_scale});
  r.tune.objective = objective_text(ts);
  r.tune.best = to.result.best_value;
  r.tune.evaluations = to.result.evaluations;
  r.tune.failures = to.result.failures;
  r.tune.iterations = to.result.iterations;
  s.entries[e.id] = std::move(r);
}

void run_entry(StudyState& s, const StudyEntry& e) {
  run_diagram(e.diagram, s.best_file(e), (s.dir / "runs" / e.id).string(), s.err);
}

void tune_and_run(StudyState& s) {
  for (const auto* group : {&s.controllers, &s.yardsticks})
    for (const auto* e : *group) {
      tune_entry(s, *e);
      run_entry(s, *e);
    }
  s.res().tune_seconds = seconds_since(s.start);
}

}  // namespace blocksim::tuning
