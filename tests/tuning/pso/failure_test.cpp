// Failing evaluations (NaN, inf, exceptions) cost the penalty, are counted, never become the best point, and
// never stop the run.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pso_test_support.hpp"

namespace blocksim::pso {
namespace {

TEST(Failures, GuardedEvaluationClassifiesResults) {
  const std::vector<double> x{1.0};
  const Evaluation ok = evaluate_guarded([](std::span<const double> v) { return v[0] * 2; }, x);
  EXPECT_FALSE(ok.failed);
  EXPECT_EQ(ok.value, 2.0);
  const Evaluation nan = evaluate_guarded([](std::span<const double>) { return std::nan(""); }, x);
  EXPECT_TRUE(nan.failed);
  EXPECT_EQ(nan.error, "objective returned nan");
  const Evaluation inf =
      evaluate_guarded([](std::span<const double>) { return -std::numeric_limits<double>::infinity(); }, x);
  EXPECT_TRUE(inf.failed);
  EXPECT_EQ(inf.error, "objective returned inf");
  const Evaluation thrown = evaluate_guarded(
      [](std::span<const double>) -> double { throw std::runtime_error("diverged at t=1.5"); }, x);
  EXPECT_TRUE(thrown.failed);
  EXPECT_EQ(thrown.error, "diverged at t=1.5");
  const Evaluation odd = evaluate_guarded([](std::span<const double>) -> double { throw 42; }, x);
  EXPECT_TRUE(odd.failed);
  EXPECT_FALSE(odd.error.empty());
}

TEST(Failures, AreCountedPenalisedAndNeverBest) {
  // Sphere in 4-D, but NaN where x0 > 0 and an exception where x1 > 2: a large part of the box fails,
  // including points far better than the true constrained best.
  std::atomic<std::size_t> failures{0};
  Problem p = make_problem(test_function("sphere"), 4);
  p.objective = [&](std::span<const double> x) -> double {
    if (x[0] > 0.0) {
      failures.fetch_add(1);
      return std::nan("");
    }
    if (x[1] > 2.0) {
      failures.fetch_add(1);
      throw std::runtime_error("blew up");
    }
    return sphere(x);
  };
  Options o = Options::defaults(Variant::constriction);
  o.iterations = 50;
  ParallelEvaluator ev(2);
  Swarm s(p, o);
  std::size_t seen_failures = 0;
  const RunResult r = run(s, ev, [&](const Swarm& sw) {
    const IterationRecord& h = sw.state().history.back();
    EXPECT_TRUE(std::isfinite(h.mean));  // statistics are over the successful evaluations
    EXPECT_GE(h.failures, seen_failures);
    if (h.failures > seen_failures) {
      EXPECT_FALSE(sw.last_error().empty());
    }
    seen_failures = h.failures;
    return true;
  });
  EXPECT_EQ(r.iterations, 50u);
  EXPECT_GT(failures.load(), 0u);
  EXPECT_EQ(r.failures, failures.load());
  EXPECT_EQ(s.state().history.back().failures, failures.load());
  EXPECT_TRUE(std::isfinite(r.best_value));
  EXPECT_LE(r.best_position[0], 0.0);
  EXPECT_LE(r.best_position[1], 2.0);
  EXPECT_EQ(r.best_value, sphere(r.best_position));
}

TEST(Failures, EverythingFailingStillRunsToTheEnd) {
  Problem p = make_problem(test_function("sphere"), 3);
  p.objective = [](std::span<const double>) -> double { throw std::runtime_error("no"); };
  for (const double penalty : {std::numeric_limits<double>::infinity(), 1e10}) {
    Options o;
    o.iterations = 10;
    o.penalty = penalty;
    const State st = testing::run_to_end(p, o, 2);
    EXPECT_EQ(st.iteration, 10u);
    EXPECT_EQ(st.failures, 200u);
    EXPECT_EQ(st.gbest_value, penalty);
    const IterationRecord& h = st.history.back();
    EXPECT_EQ(h.best, penalty);
    EXPECT_EQ(h.mean, penalty);
    EXPECT_EQ(h.worst, penalty);
    for (const double x : st.x) EXPECT_TRUE(std::isfinite(x));
  }
}

TEST(Failures, StallNeverTriggersWhileNothingHasSucceeded) {
  Problem p = make_problem(test_function("sphere"), 2);
  p.objective = [](std::span<const double>) { return std::nan(""); };
  Options o;
  o.iterations = 20;
  o.stall_iterations = 3;
  EXPECT_EQ(testing::run_to_end(p, o).iteration, 20u);
}

}  // namespace
}  // namespace blocksim::pso
