// The update rules checked by hand on tiny swarms: the random numbers are taken from the documented streams
// (particle i = base stream of the seed jumped i times; draws: x then v per dimension at start, then r1, r2
// per dimension at every move), so the expected positions are computed here independently of the swarm code.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pso_test_support.hpp"

namespace blocksim::pso {
namespace {

Problem line(double lo, double hi, Objective f) {
  Problem p;
  p.lower = {lo};
  p.upper = {hi};
  p.objective = std::move(f);
  return p;
}

TEST(SwarmUpdate, InitialSwarmComesFromTheParticleStreams) {
  Problem p;
  p.lower = {-1.0, 10.0};
  p.upper = {3.0, 20.0};
  p.objective = [](std::span<const double>) { return 0.0; };
  Options o;
  o.particles = 3;
  o.vmax = 0.25;
  o.seed = 11;
  const Swarm s(p, o);
  for (std::size_t i = 0; i < 3; ++i) {
    Xoshiro256ss rng = particle_stream(11, i);
    const double x0 = -1.0 + 4.0 * rng.uniform(), x1 = 10.0 + 10.0 * rng.uniform();
    const double v0 = 1.0 * (2.0 * rng.uniform() - 1.0), v1 = 2.5 * (2.0 * rng.uniform() - 1.0);
    EXPECT_EQ(s.state().x[2 * i], x0);
    EXPECT_EQ(s.state().x[2 * i + 1], x1);
    EXPECT_DOUBLE_EQ(s.state().v[2 * i], v0);
    EXPECT_DOUBLE_EQ(s.state().v[2 * i + 1], v1);
  }
  EXPECT_EQ(s.state().iteration, 0u);
  EXPECT_TRUE(std::isinf(s.best_value()));
}

TEST(SwarmUpdate, InertiaMoveTowardsGlobalBest) {
  // f(x) = x on [0, 10]: the particle with the smaller x is gbest after the first evaluation. Both particles
  // are their own pbest then, so v' = w v + c2 r2 (g - x).
  Options o;
  o.particles = 2;
  o.iterations = 5;
  o.w_start = o.w_end = 0.7;
  o.c1 = 1.5;
  o.c2 = 1.8;
  o.vmax = 0.4;  // 4 units
  o.seed = 3;
  Swarm s(line(0, 10, [](std::span<const double> x) { return x[0]; }), o);
  const State before = s.state();
  ParallelEvaluator ev(1);
  s.step(ev);
  const double g = std::min(before.x[0], before.x[1]);
  EXPECT_EQ(s.best_value(), g);
  EXPECT_EQ(s.state().gbest[0], g);
  for (std::size_t i = 0; i < 2; ++i) {
    Xoshiro256ss rng = before.rng[i];
    rng.uniform();  // r1 (multiplies pbest - x = 0)
    const double r2 = rng.uniform();
    double v = std::clamp(0.7 * before.v[i] + 1.8 * r2 * (g - before.x[i]), -4.0, 4.0);
    double x = before.x[i] + v;
    if (x < 0 || x > 10) {
      x = std::clamp(x, 0.0, 10.0);
      v = 0;
    }
    EXPECT_DOUBLE_EQ(s.state().v[i], v) << i;
    EXPECT_DOUBLE_EQ(s.state().x[i], x) << i;
    EXPECT_EQ(s.state().rng[i], rng) << "exactly two draws per dimension per move";
  }
}

TEST(SwarmUpdate, ConstrictionScalesTheWholeVelocity) {
  Options o = Options::defaults(Variant::constriction);
  o.particles = 1;
  o.vmax = 1.0;
  Swarm s(line(-100, 100, [](std::span<const double>) { return 1.0; }), o);
  const State before = s.state();
  ParallelEvaluator ev(1);
  s.step(ev);
  // One particle: p = g = x after the first evaluation, so v' = chi v.
  const double chi = 2.0 / (4.1 - 2.0 + std::sqrt(4.1 * 4.1 - 4.0 * 4.1));
  EXPECT_NEAR(chi, 0.7298, 5e-5);
  EXPECT_DOUBLE_EQ(s.state().v[0], chi * before.v[0]);
  EXPECT_DOUBLE_EQ(constriction_factor(4.1), chi);
}

TEST(SwarmUpdate, VelocityIsClampedToVmax) {
  Options o;
  o.particles = 2;
  o.w_start = o.w_end = 0.0;
  o.c1 = 0.0;
  o.c2 = 1000.0;  // any pull towards gbest saturates
  o.vmax = 0.01;  // 0.1 units on [0, 10]
  Swarm s(line(0, 10, [](std::span<const double> x) { return x[0]; }), o);
  ParallelEvaluator ev(1);
  s.step(ev);
  const std::size_t worse = s.state().pbest_value[0] > s.state().pbest_value[1] ? 0 : 1;
  EXPECT_DOUBLE_EQ(s.state().v[worse], -0.1);
}

TEST(SwarmUpdate, InertiaScheduleIsLinearFromFirstToLastMove) {
  Options o;
  o.iterations = 11;  // 10 moves
  EXPECT_DOUBLE_EQ(inertia_weight(o, 0), 0.9);
  EXPECT_DOUBLE_EQ(inertia_weight(o, 9), 0.4);
  EXPECT_DOUBLE_EQ(inertia_weight(o, 3), 0.9 - 0.5 * 3.0 / 9.0);
  o.w_start = o.w_end = 0.5;
  EXPECT_DOUBLE_EQ(inertia_weight(o, 4), 0.5);
}

TEST(SwarmUpdate, RingUsesTheBestOfItselfAndItsTwoNeighbours) {
  // Four particles on a line, each sitting on its own pbest; values 5, 1, 9, 3. With w = 0, c1 = 0, c2 = 1 a
  // particle moves by r2 (l - x) where l is the best of {i-1, i, i+1}: 0 -> p1, 1 stays, 2 -> p1, 3 stays
  // (its neighbours 2 and 0 are worse). The objective returns more than any pbest, so nothing changes before
  // the move.
  Options o;
  o.particles = 4;
  o.topology = Topology::ring;
  o.w_start = o.w_end = 0.0;
  o.c1 = 0.0;
  o.c2 = 1.0;
  o.vmax = 1.0;
  State st;
  st.x = {1.0, 2.0, 3.0, 4.0};
  st.v = {0, 0, 0, 0};
  st.pbest = st.x;
  st.pbest_value = {5, 1, 9, 3};
  st.gbest = {2.0};
  st.gbest_value = 1;
  for (std::uint64_t i = 0; i < 4; ++i) st.rng.push_back(particle_stream(8, i));
  Swarm s(line(0, 10, [](std::span<const double>) { return 100.0; }), o, st);
  ParallelEvaluator ev(1);
  s.step(ev);
  const double l[4] = {2.0, 2.0, 2.0, 4.0};
  for (std::size_t i = 0; i < 4; ++i) {
    Xoshiro256ss rng = st.rng[i];
    rng.uniform();
    const double r2 = rng.uniform();
    EXPECT_DOUBLE_EQ(s.state().x[i], st.x[i] + r2 * (l[i] - st.x[i])) << i;
  }
}

TEST(SwarmUpdate, PersonalAndGlobalBestsOnlyImprove) {
  Options o = Options::defaults(Variant::constriction);
  o.iterations = 40;
  Swarm s(make_problem(test_function("rastrigin"), 4), o);
  ParallelEvaluator ev(1);
  std::vector<double> prev = s.state().pbest_value;
  double prev_best = s.best_value();
  while (!s.done()) {
    s.step(ev);
    for (std::size_t i = 0; i < prev.size(); ++i) ASSERT_LE(s.state().pbest_value[i], prev[i]);
    ASSERT_LE(s.best_value(), prev_best);
    ASSERT_EQ(s.best_value(), *std::min_element(s.state().pbest_value.begin(), s.state().pbest_value.end()));
    const IterationRecord& r = s.state().history.back();
    ASSERT_EQ(r.best, s.best_value());
    ASSERT_LE(r.swarm_best, r.mean);
    ASSERT_LE(r.mean, r.worst);
    ASSERT_GE(r.swarm_best, r.best);
    prev = s.state().pbest_value;
    prev_best = s.best_value();
  }
  EXPECT_EQ(s.state().iteration, 40u);
  EXPECT_EQ(s.state().evaluations, 40u * 20u);
  EXPECT_EQ(s.stop_reason(), StopReason::iterations);
  // The reported best point is the evaluated one: the objective gives back the reported value.
  EXPECT_EQ(rastrigin(s.best_position()), s.best_value());
}

TEST(SwarmUpdate, StallCriterionStopsWhenNothingImproves) {
  Options o;
  o.stall_iterations = 5;
  o.stall_tolerance = 1e-6;
  Swarm flat(line(0, 1, [](std::span<const double>) { return 2.0; }), o);
  ParallelEvaluator ev(1);
  const RunResult r = run(flat, ev);
  // Best 2 after iteration 1 and still 2 five iterations later.
  EXPECT_EQ(r.iterations, 6u);
  EXPECT_EQ(r.reason, StopReason::stalled);
  EXPECT_FALSE(r.interrupted);

  // On the sphere constriction PSO keeps improving, though with plateaus of up to 6 iterations early on (so a
  // short window would stop it): over any 15 iterations it gains far more than 1e-6 relative.
  Options c = Options::defaults(Variant::constriction);
  c.stall_iterations = 15;
  Swarm sph(make_problem(test_function("sphere"), 5), c);
  EXPECT_EQ(run(sph, ev).reason, StopReason::iterations);
}

TEST(SwarmUpdate, CallbackCanStopAfterAnyIteration) {
  Swarm s(make_problem(test_function("sphere"), 3), Options{});
  ParallelEvaluator ev(1);
  std::size_t calls = 0;
  const RunResult r = run(s, ev, [&](const Swarm& sw) {
    ++calls;
    EXPECT_EQ(sw.state().history.size(), calls);
    return calls < 7;
  });
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.reason, StopReason::running);
  EXPECT_EQ(r.iterations, 7u);
  EXPECT_EQ(calls, 7u);
}

}  // namespace
}  // namespace blocksim::pso
