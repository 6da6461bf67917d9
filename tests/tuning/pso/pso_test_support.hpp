#pragma once
// Shared by the PSO tests: comparing whole swarm states bit for bit, and medians over seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "tuning/pso/run.hpp"
#include "tuning/pso/test_functions.hpp"

namespace blocksim::pso::testing {

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

inline ::testing::AssertionResult same_doubles(const char* what, const std::vector<double>& a,
                                               const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << what << ": sizes differ";
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i]))
      return ::testing::AssertionFailure() << what << "[" << i << "]: " << a[i] << " vs " << b[i];
  return ::testing::AssertionSuccess();
}

// Everything but wall-clock time must match to the bit.
inline ::testing::AssertionResult SameTrajectory(const State& a, const State& b) {
  if (a.iteration != b.iteration) return ::testing::AssertionFailure() << "iteration differs";
  for (auto r :
       {same_doubles("x", a.x, b.x), same_doubles("v", a.v, b.v), same_doubles("pbest", a.pbest, b.pbest),
        same_doubles("pbest_value", a.pbest_value, b.pbest_value), same_doubles("gbest", a.gbest, b.gbest)})
    if (!r) return r;
  if (!same_bits(a.gbest_value, b.gbest_value)) return ::testing::AssertionFailure() << "gbest_value differs";
  if (a.rng != b.rng) return ::testing::AssertionFailure() << "random streams differ";
  if (a.evaluations != b.evaluations || a.failures != b.failures)
    return ::testing::AssertionFailure() << "counters differ";
  if (a.history.size() != b.history.size()) return ::testing::AssertionFailure() << "history lengths differ";
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    const IterationRecord &p = a.history[k], &q = b.history[k];
    if (p.iteration != q.iteration || !same_bits(p.best, q.best) || !same_bits(p.swarm_best, q.swarm_best) ||
        !same_bits(p.mean, q.mean) || !same_bits(p.worst, q.worst) || p.evaluations != q.evaluations ||
        p.failures != q.failures)
      return ::testing::AssertionFailure() << "history record " << k << " differs";
  }
  return ::testing::AssertionSuccess();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline State run_to_end(Problem problem, const Options& options, unsigned threads = 1) {
  ParallelEvaluator evaluator(threads);
  Swarm swarm(std::move(problem), options);
  run(swarm, evaluator);
  return swarm.state();
}

}  // namespace blocksim::pso::testing
