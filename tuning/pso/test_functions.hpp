#pragma once
// Standard benchmark functions for checking and comparing the optimiser (tests, bench, `blocksim tune` self
// checks). Minimum 0 at the point given; bounds are the customary ones (Surjanovic & Bingham's catalogue).
#include <span>
#include <string_view>
#include <vector>

#include "tuning/pso/problem.hpp"

namespace blocksim::pso {

double sphere(std::span<const double> x);      // sum x^2; minimum at 0; bounds [-5.12, 5.12]
double rosenbrock(std::span<const double> x);  // sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2; at 1; [-5, 10]
double rastrigin(std::span<const double> x);   // 10 n + sum x^2 - 10 cos(2 pi x); at 0; [-5.12, 5.12]
double ackley(std::span<const double> x);      // a = 20, b = 0.2, c = 2 pi; at 0; [-32.768, 32.768]

struct TestFunction {
  std::string_view name;
  double (*f)(std::span<const double>);
  double lower;
  double upper;
};
// sphere, rosenbrock, rastrigin, ackley
std::span<const TestFunction> test_functions();
const TestFunction& test_function(std::string_view name);  // throws std::invalid_argument if unknown
Problem make_problem(const TestFunction& tf, std::size_t dimension);

}  // namespace blocksim::pso
