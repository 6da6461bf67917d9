// Does the swarm actually optimise? Median best value over seeds 1..10 on the 10-D test functions at the
// paper's budget (20 particles x 100 iterations = 2000 evaluations).
//
// Where the thresholds come from: pagmo2's PSO at this budget reaches medians of about 16 (gbest) to 21 (its
// default lbest) on Rastrigin and 8 to 16 on Rosenbrock (issue 5; reproduced by bench/pso_quality_bench), and
// constriction-gbest PSO converges linearly on the sphere (about 4 decades per 100 iterations from a box of
// +-5.12, Clerc & Kennedy 2002). Each threshold leaves a margin of roughly 1.5x (multimodal) to 10x (sphere)
// over what a correct implementation does, and sits far below what random sampling of the same 2000 points
// reaches (checked below), so an update rule with a wrong sign, a lost social or cognitive term or a broken
// neighbourhood fails them.
#include <gtest/gtest.h>

#include <string>

#include "pso_test_support.hpp"

namespace blocksim::pso {
namespace {

using testing::median;

constexpr int kSeeds = 10;
constexpr std::size_t kDim = 10;

double median_best(std::string_view function, Options options) {
  std::vector<double> best;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    options.seed = static_cast<std::uint64_t>(seed);
    best.push_back(testing::run_to_end(make_problem(test_function(function), kDim), options).gbest_value);
  }
  return median(best);
}

struct Case {
  const char* function;
  double threshold;
};

void expect_thresholds(const Options& options, std::initializer_list<Case> cases) {
  for (const Case& c : cases) {
    const double m = median_best(c.function, options);
    EXPECT_LT(m, c.threshold) << c.function;
    EXPECT_GE(m, 0.0) << c.function;  // every function is >= 0 everywhere
  }
}

TEST(PsoQuality, ConstrictionGlobal) {
  expect_thresholds(Options::defaults(Variant::constriction),
                    {{"sphere", 1e-3}, {"rosenbrock", 16.0}, {"rastrigin", 22.0}, {"ackley", 1.0}});
}

TEST(PsoQuality, ConstrictionRing) {
  // The ring shares information slowly, so at this budget it is behind gbest on every function here.
  Options o = Options::defaults(Variant::constriction);
  o.topology = Topology::ring;
  expect_thresholds(o, {{"sphere", 0.05}, {"rosenbrock", 40.0}, {"rastrigin", 28.0}, {"ackley", 3.0}});
}

TEST(PsoQuality, PaperInertiaWeight) {  // w 0.9 -> 0.4, c1 = c2 = 2
  expect_thresholds(Options::defaults(Variant::inertia),
                    {{"sphere", 2e-2}, {"rosenbrock", 30.0}, {"rastrigin", 30.0}, {"ackley", 3.0}});
}

TEST(PsoQuality, PaperConstantInertia) {  // w = 0.5, c1 = c2 = 2
  Options o = Options::defaults(Variant::inertia);
  o.w_start = o.w_end = 0.5;
  expect_thresholds(o, {{"sphere", 1e-3}, {"rosenbrock", 30.0}, {"rastrigin", 22.0}, {"ackley", 1.0}});
}

// The control: uniform random sampling with the same 2000 evaluations misses every threshold above (its
// medians are about 18, 1.5e4, 80 and 18), so passing them says something about the swarm.
TEST(PsoQuality, RandomSearchMissesTheThresholds) {
  for (const auto& [function, loosest] :
       {std::pair{"sphere", 0.05}, {"rosenbrock", 40.0}, {"rastrigin", 30.0}, {"ackley", 3.0}}) {
    const TestFunction& tf = test_function(function);
    std::vector<double> best;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      Xoshiro256ss rng = Xoshiro256ss::from_seed(static_cast<std::uint64_t>(seed));
      double b = 1e300;
      std::vector<double> x(kDim);
      for (int k = 0; k < 2000; ++k) {
        for (double& xi : x) xi = tf.lower + (tf.upper - tf.lower) * rng.uniform();
        b = std::min(b, tf.f(x));
      }
      best.push_back(b);
    }
    EXPECT_GT(median(best), 2.0 * loosest) << function;
  }
}

// The same control through the swarm: `variant: random` resamples every particle uniformly each iteration, so
// at the same budget it lands where the hand-written sampling above does, far from every swarm threshold.
TEST(PsoQuality, RandomVariantIsRandomSearch) {
  Options o = Options::defaults(Variant::random);
  for (const auto& [function, loosest] :
       {std::pair{"sphere", 0.05}, {"rosenbrock", 40.0}, {"rastrigin", 30.0}, {"ackley", 3.0}}) {
    EXPECT_GT(median_best(function, o), 2.0 * loosest) << function;
  }
}

}  // namespace
}  // namespace blocksim::pso
