#pragma once
// Evaluating a batch of points: the swarm hands over all particle positions of an iteration at once and gets
// one Evaluation per point back, in the same order. Which thread evaluated which point does not matter, so
// results are the same for any number of threads.
#include <cstddef>
#include <span>
#include <string>

#include "tuning/pso/problem.hpp"
#include "tuning/pso/thread_pool.hpp"

namespace blocksim::pso {

struct Evaluation {
  double value = 0.0;
  bool failed = false;
  // Stopped early (see Evaluator::evaluate_within): `value` is a lower bound of the objective that is already
  // above the bound it was given, not the objective itself.
  bool stopped = false;
  std::string error;  // why it failed (exception message or "objective returned nan"), empty otherwise
};

// Calls `f(x)` and turns a non-finite result or an exception into a failed Evaluation.
Evaluation evaluate_guarded(const Objective& f, std::span<const double> x) noexcept;

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // `points` holds out.size() points of problem.dimension() values each, row after row, in user space.
  // Must fill every element of `out` and must not throw for a failing point (mark it failed instead).
  virtual void evaluate(const Problem& problem, std::span<const double> points,
                        std::span<Evaluation> out) = 0;

  // The same, where only values below bounds[i] matter for point i (the swarm passes each particle's personal
  // best: a worse value changes nothing). An evaluator that can see a point's objective pass its bound before
  // the end may stop there and return a stopped Evaluation holding a lower bound above bounds[i]; the swarm
  // then moves exactly as if it had the full value. Empty bounds, or the default, evaluate everything fully.
  virtual void evaluate_within(const Problem& problem, std::span<const double> points,
                               std::span<const double> bounds, std::span<Evaluation> out) {
    (void)bounds;
    evaluate(problem, points, out);
  }
};

// Evaluates problem.objective on a thread pool. Custom evaluators (e.g. one simulation Context per worker)
// can use a ThreadPool the same way: the worker id passed to the task indexes per-thread scratch data.
class ParallelEvaluator final : public Evaluator {
 public:
  explicit ParallelEvaluator(unsigned threads = 0) : pool_(threads) {}
  unsigned threads() const { return pool_.size(); }
  void evaluate(const Problem& problem, std::span<const double> points, std::span<Evaluation> out) override;

 private:
  ThreadPool pool_;
};

}  // namespace blocksim::pso
