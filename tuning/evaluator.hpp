#pragma once
// Evaluating parameter points of a tune spec: one compiled Diagram shared by all workers, a Context built per
// evaluation and scenario (Context(diagram, params) then simulate with logs in memory), the objective from
// those logs. Nothing is written to disk. Each result is a pure function of the point (fresh Context, no
// shared mutable state, fixed scenario and term order), so results do not depend on the thread count.
#include <atomic>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "scheduler/context.hpp"
#include "scheduler/simulator.hpp"
#include "tuning/objective.hpp"
#include "tuning/pso/evaluator.hpp"
#include "tuning/pso/thread_pool.hpp"
#include "tuning/spec.hpp"

namespace blocksim::tuning {

struct PointResult {
  bool ok = false;            // every scenario ran to t_end and every term is finite
  bool stopped = false;       // stopped early: `total` is a lower bound above the bound it was given
  bool run_failed = false;    // a simulation failed (NaN/Inf, budget, bad parameter value): terms are NaN
  std::string error;          // the first problem, prefixed with the scenario when there are several
  std::vector<double> terms;  // per term: mean over scenarios
  double total = 0;           // sum(weight * term); NaN unless every term is finite
};

class Evaluator final : public pso::Evaluator {
 public:
  // Resolves the objective and checks every tunable and scenario target against the diagram (InputError at
  // the spec's location). `threads` 0 = all cores.
  Evaluator(std::shared_ptr<const Diagram> diagram, const Spec& spec, unsigned threads);

  unsigned threads() const { return pool_.size(); }
  const CompiledObjective& objective() const { return objective_; }
  const SolverSpec& solver() const { return solver_; }
  std::size_t scenarios() const { return spec_.scenarios.size(); }

  // pso::Evaluator: points are tunable values in spec order. A point that is not ok is a failed Evaluation.
  void evaluate(const pso::Problem& problem, std::span<const double> points,
                std::span<pso::Evaluation> out) override;
  // With early stopping (spec `run: {early_stop: true}`, the default, and an objective with a lower bound,
  // see CompiledObjective): a run stops once the point's objective is sure to end above bounds[i].
  void evaluate_within(const pso::Problem& problem, std::span<const double> points,
                       std::span<const double> bounds, std::span<pso::Evaluation> out) override;
  bool early_stop() const { return early_stop_; }

  // Evaluations so far, those stopped early, and the simulated time they took against what running all of
  // them to the end would take.
  struct Effort {
    long long evaluations = 0, stopped = 0;
    double simulated_s = 0, full_s = 0;
  };
  Effort effort() const;

  // For work shared with other consumers (the MPI ranks, tuning/cluster.hpp): runs task(worker) on every
  // thread of the pool (the caller is worker 0) and returns when each has returned. A task claims points
  // itself until none are left; a worker may run two tasks one after the other, never two at once.
  void on_every_worker(const std::function<void(unsigned worker)>& task);
  // One point with worker `worker`'s scratch (one call at a time per worker), below `bound` (+inf: to the
  // end). Never throws: an allocation failure is a failed result.
  PointResult evaluate_on(unsigned worker, const ParameterSet& set, double bound);

  // Arbitrary parameter sets (the sweep): each is applied on top of every scenario's set.
  void evaluate_sets(std::span<const ParameterSet> sets, std::span<PointResult> out);

  // The assignments of a tunable point.
  ParameterSet tunable_set(std::span<const double> point) const;

  // One evaluation on the calling thread with its own scratch (thread-safe; pso::Problem::objective).
  PointResult evaluate_one(const ParameterSet& set) const;

  // Runs one scenario of `set` and hands back the Context with its logs (to write the best run's scopes).
  std::unique_ptr<Context> run_scenario(const ParameterSet& set, std::size_t scenario,
                                        RunResult& result) const;

 private:
  struct Workspace {
    ObjectiveWorkspace objective;
    std::vector<double> values, done;  // this scenario's terms; the sum of the finished scenarios' terms
    CompiledObjective::Partial partial;
    RunOptions options;  // records only the objective's scopes
  };
  Workspace make_workspace() const;
  // `bound`: stop early once the objective is sure to exceed it (+inf: never).
  PointResult evaluate_with(const ParameterSet& set, Workspace& w, double bound) const;
  std::unique_ptr<Context> run_scenario(const ParameterSet& set, std::size_t scenario,
                                        const RunOptions& options, RunResult& result) const;
  void count(const RunResult& run, bool stopped) const;

  std::shared_ptr<const Diagram> diagram_;
  const Spec& spec_;
  SolverSpec solver_;
  RunOptions run_options_;
  CompiledObjective objective_;
  std::vector<Workspace> work_;  // one per worker
  pso::ThreadPool pool_;
  bool early_stop_ = false;
  std::size_t total_rows_ = 0;  // log rows of a whole run
  mutable std::atomic<long long> evaluations_{0}, stopped_{0}, simulated_us_{0};
};

// What the swarm sees of a point's result: its total, failed unless ok or stopped early.
pso::Evaluation to_evaluation(const PointResult& r);

// Totals of two parts of a job (rank 0 and the other ranks).
Evaluator::Effort operator+(const Evaluator::Effort& a, const Evaluator::Effort& b);

// The pso::Problem of a spec: tunables as dimensions, objective through `evaluator` (identity: the spec's
// canonical text and a hash of the diagram file, so a checkpoint of another spec is refused).
pso::Problem make_problem(const Spec& spec, const Evaluator& evaluator);

}  // namespace blocksim::tuning
