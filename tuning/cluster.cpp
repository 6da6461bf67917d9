#include "tuning/cluster.hpp"

namespace blocksim::tuning {

void ClusterEvaluator::evaluate_within(const pso::Problem& problem, std::span<const double> points,
                                       std::span<const double> bounds, std::span<pso::Evaluation> out) {
  results_.resize(out.size());
  cluster_.evaluate(local_, map_, problem.dimension(), points, bounds, results_);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = to_evaluation(results_[i]);
}

}  // namespace blocksim::tuning
