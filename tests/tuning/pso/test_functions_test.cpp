// Values at the known minima and at hand-computed points.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tuning/pso/test_functions.hpp"

namespace blocksim::pso {
namespace {

TEST(TestFunctions, MinimaAreZero) {
  const std::vector<double> zero(10, 0.0), one(10, 1.0);
  EXPECT_EQ(sphere(zero), 0.0);
  EXPECT_EQ(rosenbrock(one), 0.0);
  EXPECT_EQ(rastrigin(zero), 0.0);
  EXPECT_NEAR(ackley(zero), 0.0, 1e-15);
}

TEST(TestFunctions, HandComputedPoints) {
  EXPECT_DOUBLE_EQ(sphere(std::vector<double>{1, -2, 3}), 14.0);
  // (x1, x2) = (0, 0): 100 (0 - 0)^2 + (1 - 0)^2 = 1; (1, 2): 100 (2 - 1)^2 + 0 = 100.
  EXPECT_DOUBLE_EQ(rosenbrock(std::vector<double>{0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(rosenbrock(std::vector<double>{1, 2}), 100.0);
  // Integer points: cos(2 pi k) = 1, so each term is k^2 - 10 + 10 = k^2.
  EXPECT_NEAR(rastrigin(std::vector<double>(10, 1.0)), 10.0, 1e-12);
  EXPECT_NEAR(rastrigin(std::vector<double>{2, -3}), 13.0, 1e-12);
  // x = 1 everywhere: -20 e^-0.2 - e^1 + 20 + e = 20 (1 - e^-0.2).
  EXPECT_NEAR(ackley(std::vector<double>(10, 1.0)), 20.0 * (1.0 - std::exp(-0.2)), 1e-12);
}

TEST(TestFunctions, CatalogueAndProblems) {
  EXPECT_EQ(test_functions().size(), 4u);
  EXPECT_EQ(test_function("ackley").lower, -32.768);
  EXPECT_THROW(test_function("griewank"), std::invalid_argument);
  const Problem p = make_problem(test_function("rosenbrock"), 3);
  EXPECT_EQ(p.dimension(), 3u);
  EXPECT_EQ(p.lower[2], -5.0);
  EXPECT_EQ(p.upper[0], 10.0);
  EXPECT_DOUBLE_EQ(p.objective(std::vector<double>{1, 1, 1}), 0.0);
}

}  // namespace
}  // namespace blocksim::pso
