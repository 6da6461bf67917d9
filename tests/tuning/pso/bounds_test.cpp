// Every point handed to the objective lies inside the box, for both bound rules, with speeds far above the
// range, and for log-scale dimensions (where exp(log(x)) rounding could otherwise step outside).
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>

#include "pso_test_support.hpp"

namespace blocksim::pso {
namespace {

// Wraps an objective and keeps every point it was called with.
struct Recorder {
  std::mutex mutex;
  std::vector<std::vector<double>> points;
  Objective wrap(Objective f) {
    return [this, f](std::span<const double> x) {
      {
        std::lock_guard lock(mutex);
        points.emplace_back(x.begin(), x.end());
      }
      return f(x);
    };
  }
};

Problem mixed_problem() {
  Problem p;
  p.lower = {-1.0, 1e-3, 0.1, 5.0};
  p.upper = {1.0, 1e3, 200.0, 5.5};
  p.log_scale = {false, true, true, false};
  // Minimum on or near the bounds, so the swarm pushes against them.
  p.objective = [](std::span<const double> x) {
    return std::abs(x[0] - 1.0) + std::abs(std::log10(x[1]) + 3.0) + std::abs(x[2] - 200.0) + (x[3] - 5.0);
  };
  return p;
}

void expect_inside(const Problem& p, const std::vector<std::vector<double>>& points) {
  ASSERT_FALSE(points.empty());
  for (const auto& x : points)
    for (std::size_t d = 0; d < p.dimension(); ++d) {
      ASSERT_GE(x[d], p.lower[d]) << "dimension " << d;
      ASSERT_LE(x[d], p.upper[d]) << "dimension " << d;
    }
}

class BoundsTest : public ::testing::TestWithParam<std::tuple<BoundHandling, double, Variant>> {};

TEST_P(BoundsTest, NoEvaluatedPointLeavesTheBox) {
  const auto [bounds, vmax, variant] = GetParam();
  Options o = Options::defaults(variant);
  o.bounds = bounds;
  o.vmax = vmax;
  o.iterations = 60;
  Recorder rec;
  Problem p = mixed_problem();
  p.objective = rec.wrap(p.objective);
  const State st = testing::run_to_end(p, o, 2);
  expect_inside(p, rec.points);
  EXPECT_EQ(rec.points.size(), 60u * 20u);
  // The stored search-space state is inside the (log) box too.
  for (std::size_t k = 0; k < st.x.size(); ++k) {
    const std::size_t d = k % p.dimension();
    ASSERT_GE(st.x[k], search_lower(p, d));
    ASSERT_LE(st.x[k], search_upper(p, d));
  }
}

std::string case_name(const ::testing::TestParamInfo<BoundsTest::ParamType>& info) {
  const BoundHandling bounds = std::get<0>(info.param);
  const double vmax = std::get<1>(info.param);
  const Variant variant = std::get<2>(info.param);
  return std::string(to_string(bounds)) + "_vmax" + std::to_string(static_cast<int>(vmax * 10)) + "_" +
         std::string(to_string(variant));
}

INSTANTIATE_TEST_SUITE_P(Rules, BoundsTest,
                         ::testing::Combine(::testing::Values(BoundHandling::clamp, BoundHandling::reflect),
                                            ::testing::Values(0.2, 1.0, 3.0),
                                            ::testing::Values(Variant::inertia, Variant::constriction,
                                                              Variant::random)),
                         case_name);

// f = x on [0, 1], one dimension.
Problem identity_on_unit_box() {
  Problem p;
  p.lower = {0.0};
  p.upper = {1.0};
  p.objective = [](std::span<const double> x) { return x[0]; };
  return p;
}

TEST(Bounds, ClampStopsAtTheBoundAndZeroesThatVelocity) {
  // One particle, f = x on [0, 1]: it is its own best, so v' = w v. Large w and vmax drive it out of the box
  // at once; clamp parks it on a bound with zero velocity.
  const Problem p = identity_on_unit_box();
  Options o;
  o.particles = 1;
  o.w_start = o.w_end = 50.0;
  o.vmax = 1.0;
  Swarm s(p, o);
  ParallelEvaluator ev(1);
  const double v0 = s.state().v[0], x0 = s.state().x[0];
  s.step(ev);
  const double target = x0 + std::clamp(50.0 * v0, -1.0, 1.0);
  if (target < 0.0 || target > 1.0) {
    EXPECT_EQ(s.state().x[0], target < 0.0 ? 0.0 : 1.0);
    EXPECT_EQ(s.state().v[0], 0.0);
  } else {
    ADD_FAILURE() << "seed did not push the particle out; pick another";
  }
}

TEST(Bounds, ReflectMirrorsThePositionAndReversesTheVelocity) {
  const Problem p = identity_on_unit_box();
  Options o;
  o.particles = 1;
  o.bounds = BoundHandling::reflect;
  o.w_start = o.w_end = 1.0;
  o.vmax = 0.9;
  // Start at 0.8 moving +0.5: the step lands at 1.3, mirrored to 0.7 with velocity -0.5.
  State st;
  st.x = {0.8};
  st.v = {0.5};
  st.pbest = st.x;
  st.pbest_value = {std::numeric_limits<double>::infinity()};
  st.gbest = st.x;
  st.gbest_value = std::numeric_limits<double>::infinity();
  st.rng = {particle_stream(1, 0)};
  Swarm s(p, o, st);
  ParallelEvaluator ev(1);
  s.step(ev);
  EXPECT_DOUBLE_EQ(s.state().x[0], 0.7);
  EXPECT_DOUBLE_EQ(s.state().v[0], -0.5);
}

TEST(Bounds, LogScaleSearchesUniformlyInLogAndMapsBackExactlyIntoBounds) {
  Problem p;
  p.lower = {1e-3};
  p.upper = {1e3};
  p.log_scale = {true};
  Recorder rec;
  p.objective = rec.wrap([](std::span<const double> x) { return std::pow(std::log10(x[0]) + 2.0, 2); });
  Options o = Options::defaults(Variant::constriction);
  o.particles = 400;
  o.iterations = 1;
  testing::run_to_end(p, o);
  // Uniform in log: about half the initial points below the geometric mean 1 (uniform in x would give 0.1 %).
  std::size_t below = 0;
  for (const auto& x : rec.points) below += x[0] < 1.0;
  EXPECT_NEAR(static_cast<double>(below) / 400.0, 0.5, 0.1);
  expect_inside(p, rec.points);

  // The bounds themselves map back to exactly lower and upper.
  EXPECT_EQ(to_user(p, 0, search_lower(p, 0)), 1e-3);
  EXPECT_EQ(to_user(p, 0, search_upper(p, 0)), 1e3);
  EXPECT_EQ(to_user(p, 0, search_upper(p, 0) + 1e-12), 1e3);

  // And the optimiser finds the minimum at x = 0.01 in log space.
  o.particles = 20;
  o.iterations = 100;
  Swarm s(p, o);
  ParallelEvaluator ev(1);
  run(s, ev);
  EXPECT_NEAR(s.best_position()[0], 0.01, 1e-4);
}

}  // namespace
}  // namespace blocksim::pso
