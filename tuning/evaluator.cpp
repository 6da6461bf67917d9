#include "tuning/evaluator.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace {

CompiledObjective compile_objective(const std::shared_ptr<const Diagram>& diagram, const Spec& spec) {
  const Context probe(diagram);  // scope labels do not depend on parameter values
  return CompiledObjective(spec, probe);
}

ParamExpr number_expr(double v, const SourceLoc& loc) {
  ParamExpr e;
  e.kind = ParamExpr::Kind::Number;
  e.number = v;
  e.text = format_number(v);
  e.loc = loc;
  return e;
}

// A representative point of a tunable's range, to try the parameters once before tuning.
double middle(const Tunable& t) {
  return t.log_scale ? std::sqrt(t.lower * t.upper) : 0.5 * (t.lower + t.upper);
}

std::uint64_t fnv1a_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : ss.str()) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// Stops a scenario's run once the point's objective is sure to end above `bound`: the finished scenarios'
// terms plus this run's lower bounds (CompiledObjective::partial_terms), averaged and weighted exactly as
// evaluate_with() does with the full values, so the bound never exceeds the value it stands for.
class EarlyStop final : public RunMonitor {
 public:
  EarlyStop(const CompiledObjective& objective, std::size_t total_rows, std::size_t scenarios, double bound,
            std::span<const double> done, CompiledObjective::Partial& partial, std::span<double> scratch)
      : objective_(objective),
        total_rows_(total_rows),
        scenarios_(static_cast<double>(scenarios)),
        bound_(bound),
        done_(done),
        partial_(partial),
        scratch_(scratch) {}

  bool keep_going(const Context& ctx, double /*t*/) override {
    if ((++calls_ & 31) != 0) return true;  // every 32 rows: the sums catch up in one pass
    objective_.partial_terms(ctx, total_rows_, partial_, scratch_);
    for (std::size_t k = 0; k < scratch_.size(); ++k) scratch_[k] = (done_[k] + scratch_[k]) / scenarios_;
    lower_ = objective_.weighted_sum(scratch_);
    return !(lower_ > bound_);
  }
  double lower() const { return lower_; }

 private:
  const CompiledObjective& objective_;
  std::size_t total_rows_;
  double scenarios_, bound_;
  std::span<const double> done_;
  CompiledObjective::Partial& partial_;
  std::span<double> scratch_;
  unsigned calls_ = 0;
  double lower_ = 0;
};

}  // namespace

Evaluator::Evaluator(std::shared_ptr<const Diagram> diagram, const Spec& spec, unsigned threads)
    : diagram_(std::move(diagram)),
      spec_(spec),
      solver_(solver_for(spec, diagram_->solver())),
      objective_(compile_objective(diagram_, spec)),
      pool_(threads) {
  check_solver(*diagram_, solver_);
  run_options_.record = true;
  run_options_.wall_budget_s = spec.run.wall_budget_s;
  const double log_dt = solver_.log_dt > 0 ? solver_.log_dt : solver_.dt;
  if (log_dt > 0) total_rows_ = static_cast<std::size_t>(std::floor(solver_.t_end / log_dt + 1e-6)) + 2;
  early_stop_ = spec.run.early_stop && objective_.has_lower_bound() && total_rows_ > 0;
  for (std::size_t i = 0; i < pool_.size(); ++i) work_.push_back(make_workspace());

  // Every name must exist; then one Context per scenario at the middle of the ranges catches what only
  // building the blocks can (an index past a vector's end, a value that reshapes a block) at the spec's line.
  ParameterSet mid;
  for (const Tunable& t : spec.tunables) mid.set(t.name, number_expr(middle(t), t.loc), t.loc);
  diagram_->check_targets(mid);
  for (const Scenario& s : spec.scenarios) {
    diagram_->check_targets(s.set);
    ParameterSet set = s.set;
    set.append(mid);
    const Context trial(diagram_, set);
  }
}

ParameterSet Evaluator::tunable_set(std::span<const double> point) const {
  ParameterSet set;
  for (std::size_t d = 0; d < spec_.tunables.size(); ++d) set.set(spec_.tunables[d].name, point[d]);
  return set;
}

std::unique_ptr<Context> Evaluator::run_scenario(const ParameterSet& set, std::size_t scenario,
                                                 RunResult& result) const {
  return run_scenario(set, scenario, run_options_, result);
}

std::unique_ptr<Context> Evaluator::run_scenario(const ParameterSet& set, std::size_t scenario,
                                                 const RunOptions& options, RunResult& result) const {
  ParameterSet all = spec_.scenarios[scenario].set;
  all.append(set);
  auto ctx = std::make_unique<Context>(diagram_, all);
  result = simulate(*ctx, solver_, options);
  return ctx;
}

Evaluator::Workspace Evaluator::make_workspace() const {
  Workspace w;
  w.values.resize(objective_.size());
  w.done.resize(objective_.size());
  w.partial = objective_.make_partial();
  w.options = run_options_;
  w.options.scopes = objective_.scopes();
  return w;
}

void Evaluator::count(const RunResult& run, bool stopped) const {
  evaluations_.fetch_add(1, std::memory_order_relaxed);
  if (stopped) stopped_.fetch_add(1, std::memory_order_relaxed);
  simulated_us_.fetch_add(static_cast<long long>(std::llround(run.t * 1e6)), std::memory_order_relaxed);
}

Evaluator::Effort Evaluator::effort() const {
  Effort e;
  e.evaluations = evaluations_.load();
  e.stopped = stopped_.load();
  e.simulated_s = static_cast<double>(simulated_us_.load()) * 1e-6;
  e.full_s = static_cast<double>(e.evaluations) * solver_.t_end;
  return e;
}

PointResult Evaluator::evaluate_with(const ParameterSet& set, Workspace& w, double bound) const {
  PointResult r;
  const std::size_t nterms = objective_.size(), nscen = spec_.scenarios.size();
  r.terms.assign(nterms, 0.0);
  const auto fail = [&](std::size_t s, const std::string& why) {
    if (r.error.empty()) r.error = nscen > 1 ? "scenario " + std::to_string(s + 1) + ": " + why : why;
  };
  const bool bounded = early_stop_ && bound < std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < nscen && !r.run_failed; ++s) {
    try {
      std::copy(r.terms.begin(), r.terms.end(), w.done.begin());
      w.partial.reset();
      EarlyStop monitor(objective_, total_rows_, nscen, bound, w.done, w.partial, w.values);
      w.options.monitor = bounded ? &monitor : nullptr;
      RunResult run;
      const auto ctx = run_scenario(set, s, w.options, run);
      count(run, run.stopped);
      if (run.stopped) {
        r.stopped = true;
        r.total = monitor.lower();
        r.error =
            "stopped early: the objective passed " + format_number(bound) + " at t=" + format_number(run.t);
        return r;
      }
      if (!run.ok) {
        r.run_failed = true;
        fail(s, run.message);
        break;
      }
      const std::string undefined = objective_.compute(*ctx, w.objective, w.values);
      if (!undefined.empty()) fail(s, undefined);
      for (std::size_t k = 0; k < nterms; ++k) r.terms[k] += w.values[k];
    } catch (const std::exception& e) {  // a parameter value a block refuses, a metric precondition
      r.run_failed = true;
      fail(s, e.what());
    }
  }
  if (r.run_failed) {
    r.terms.assign(nterms, std::nan(""));
    r.total = std::nan("");
    return r;
  }
  for (double& v : r.terms) v /= static_cast<double>(nscen);
  r.total = objective_.weighted_sum(r.terms);
  r.ok = r.error.empty() && std::isfinite(r.total);
  if (!r.ok && r.error.empty()) r.error = "objective is " + format_number(r.total);
  return r;
}

PointResult Evaluator::evaluate_one(const ParameterSet& set) const {
  Workspace w = make_workspace();
  return evaluate_with(set, w, std::numeric_limits<double>::infinity());
}

void Evaluator::evaluate(const pso::Problem& problem, std::span<const double> points,
                         std::span<pso::Evaluation> out) {
  evaluate_within(problem, points, {}, out);
}

pso::Evaluation to_evaluation(const PointResult& r) {
  pso::Evaluation e;
  e.value = r.total;
  e.stopped = r.stopped;
  e.failed = !r.ok && !r.stopped;
  e.error = r.stopped ? "" : r.error;
  return e;
}

Evaluator::Effort operator+(const Evaluator::Effort& a, const Evaluator::Effort& b) {
  return {.evaluations = a.evaluations + b.evaluations,
          .stopped = a.stopped + b.stopped,
          .simulated_s = a.simulated_s + b.simulated_s,
          .full_s = a.full_s + b.full_s};
}

PointResult Evaluator::evaluate_on(unsigned worker, const ParameterSet& set, double bound) {
  try {
    return evaluate_with(set, work_[worker], bound);
  } catch (const std::exception& ex) {  // only allocation failure can get here
    PointResult r;
    r.run_failed = true;
    r.error = ex.what();
    r.terms.assign(objective_.size(), std::nan(""));
    r.total = std::nan("");
    return r;
  }
}

void Evaluator::on_every_worker(const std::function<void(unsigned worker)>& task) {
  pool_.parallel_for(pool_.size(), [&task](std::size_t, unsigned worker) { task(worker); });
}

void Evaluator::evaluate_within(const pso::Problem& problem, std::span<const double> points,
                                std::span<const double> bounds, std::span<pso::Evaluation> out) {
  const std::size_t dim = problem.dimension();
  pool_.parallel_for(out.size(), [&](std::size_t i, unsigned worker) {
    const double bound = i < bounds.size() ? bounds[i] : std::numeric_limits<double>::infinity();
    try {
      out[i] = to_evaluation(evaluate_on(worker, tunable_set(points.subspan(i * dim, dim)), bound));
    } catch (const std::exception& ex) {  // only allocation failure can get here
      out[i] = pso::Evaluation{.value = 0.0, .failed = true, .stopped = false, .error = ex.what()};
    }
  });
}

void Evaluator::evaluate_sets(std::span<const ParameterSet> sets, std::span<PointResult> out) {
  pool_.parallel_for(out.size(), [&](std::size_t i, unsigned worker) {
    out[i] = evaluate_on(worker, sets[i], std::numeric_limits<double>::infinity());
  });
}

pso::Problem make_problem(const Spec& spec, const Evaluator& evaluator) {
  pso::Problem p;
  for (const Tunable& t : spec.tunables) {
    p.lower.push_back(t.lower);
    p.upper.push_back(t.upper);
    p.log_scale.push_back(t.log_scale);
    p.names.push_back(t.name);
  }
  char hash[17];
  const auto res = std::to_chars(hash, hash + 16, fnv1a_file(spec.diagram), 16);
  p.identity = spec.canonical + ";diagram_file=" + std::string(hash, res.ptr);
  p.objective = [&evaluator](std::span<const double> x) {
    const PointResult r = evaluator.evaluate_one(evaluator.tunable_set(x));
    if (!r.ok) throw std::runtime_error(r.error);
    return r.total;
  };
  return p;
}

}  // namespace blocksim::tuning
