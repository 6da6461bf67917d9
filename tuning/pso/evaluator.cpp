#include "tuning/pso/evaluator.hpp"

#include <cmath>
#include <exception>

namespace blocksim::pso {

Evaluation evaluate_guarded(const Objective& f, std::span<const double> x) noexcept {
  Evaluation e;
  try {
    e.value = f(x);
    if (!std::isfinite(e.value)) {
      e.failed = true;
      e.error = std::isnan(e.value) ? "objective returned nan" : "objective returned inf";
    }
  } catch (const std::exception& ex) {
    e.failed = true;
    e.error = ex.what();
  } catch (...) {
    e.failed = true;
    e.error = "objective threw an exception";
  }
  return e;
}

void ParallelEvaluator::evaluate(const Problem& problem, std::span<const double> points,
                                 std::span<Evaluation> out) {
  // One pointer captured, so the task fits std::function's small buffer and a step allocates nothing here.
  struct Batch {
    const Problem& problem;
    std::span<const double> points;
    std::span<Evaluation> out;
  } batch{problem, points, out};
  pool_.parallel_for(out.size(), [b = &batch](std::size_t i, unsigned) {
    const std::size_t dim = b->problem.dimension();
    b->out[i] = evaluate_guarded(b->problem.objective, b->points.subspan(i * dim, dim));
  });
}

}  // namespace blocksim::pso
