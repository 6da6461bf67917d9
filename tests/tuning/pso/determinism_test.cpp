// The same seed gives the same swarm, to the bit, whatever the number of threads and however long each
// evaluation takes (completion order is scrambled on purpose).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "pso_test_support.hpp"

namespace blocksim::pso {
namespace {

using testing::SameTrajectory;

// Rastrigin with a run time that depends on the point, so threads finish in a different order every time.
Problem uneven_rastrigin() {
  Problem p = make_problem(test_function("rastrigin"), 6);
  p.objective = [](std::span<const double> x) {
    const auto us = static_cast<int>(std::abs(x[0]) * 40.0) % 60;
    std::this_thread::sleep_for(std::chrono::microseconds(us));
    return rastrigin(x);
  };
  return p;
}

TEST(Determinism, BitIdenticalFor1_2And4Threads) {
  for (const Topology topology : {Topology::global, Topology::ring}) {
    Options o = Options::defaults(Variant::constriction);
    o.topology = topology;
    o.iterations = 30;
    o.seed = 77;
    const State one = testing::run_to_end(uneven_rastrigin(), o, 1);
    const State two = testing::run_to_end(uneven_rastrigin(), o, 2);
    const State four = testing::run_to_end(uneven_rastrigin(), o, 4);
    EXPECT_TRUE(SameTrajectory(one, two));
    EXPECT_TRUE(SameTrajectory(one, four));
    EXPECT_EQ(one.iteration, 30u);
  }
}

TEST(Determinism, InertiaWithFailuresAndReflectionToo) {
  Problem p = uneven_rastrigin();
  const Objective inner = p.objective;
  p.objective = [inner](std::span<const double> x) { return x[1] > 3.0 ? std::nan("") : inner(x); };
  Options o;
  o.bounds = BoundHandling::reflect;
  o.iterations = 25;
  const State one = testing::run_to_end(p, o, 1);
  EXPECT_GT(one.failures, 0u);
  EXPECT_TRUE(SameTrajectory(one, testing::run_to_end(p, o, 4)));
}

TEST(Determinism, SeedsGiveDifferentRuns) {
  Options a, b;
  b.seed = a.seed + 1;
  a.iterations = b.iterations = 5;
  const Problem p = make_problem(test_function("sphere"), 3);
  EXPECT_FALSE(SameTrajectory(testing::run_to_end(p, a), testing::run_to_end(p, b)));
}

}  // namespace
}  // namespace blocksim::pso
