#include "tuning/pso/test_functions.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace blocksim::pso {

double sphere(std::span<const double> x) {
  double s = 0.0;
  for (const double v : x) s += v * v;
  return s;
}

double rosenbrock(std::span<const double> x) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
    s += 100.0 * a * a + b * b;
  }
  return s;
}

double rastrigin(std::span<const double> x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (const double v : x) s += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return s;
}

double ackley(std::span<const double> x) {
  double sq = 0.0, cs = 0.0;
  for (const double v : x) {
    sq += v * v;
    cs += std::cos(2.0 * std::numbers::pi * v);
  }
  const double n = static_cast<double>(x.size());
  return -20.0 * std::exp(-0.2 * std::sqrt(sq / n)) - std::exp(cs / n) + 20.0 + std::numbers::e;
}

std::span<const TestFunction> test_functions() {
  static constexpr std::array<TestFunction, 4> kAll{{
      {"sphere", sphere, -5.12, 5.12},
      {"rosenbrock", rosenbrock, -5.0, 10.0},
      {"rastrigin", rastrigin, -5.12, 5.12},
      {"ackley", ackley, -32.768, 32.768},
  }};
  return kAll;
}

const TestFunction& test_function(std::string_view name) {
  for (const TestFunction& tf : test_functions())
    if (tf.name == name) return tf;
  throw std::invalid_argument("unknown test function '" + std::string(name) + "'");
}

Problem make_problem(const TestFunction& tf, std::size_t dimension) {
  Problem p;
  p.lower.assign(dimension, tf.lower);
  p.upper.assign(dimension, tf.upper);
  p.identity = std::string(tf.name) + "-" + std::to_string(dimension);
  p.objective = tf.f;
  return p;
}

}  // namespace blocksim::pso
