#pragma once
// The step response of a linearised diagram beside the diagram's own (`blocksim step`): a step of size
// `amplitude` in every --in element at t = 0 from the operating point, the outputs as deviations from their
// operating values. The linear model's is exact at the sample instants (a continuous model held by a zero-order
// hold over each interval, which a step is); the diagram's integrates f(x, u) itself with the classic
// Runge-Kutta method at `substeps` steps per interval (a sampled diagram: its own update, step by step).
#include <vector>

#include "design/linearize.hpp"

namespace blocksim::design {

struct StepData {
  std::vector<double> t;
  std::vector<std::vector<double>> linear, nonlinear;  // per output, per time
};

// `points` times from 0 to t_end (a sampled model: every sample up to t_end). A sampled loop (continuous and
// sampled states) is an InputError: its diagram between hits is not f(x, u).
StepData step_response(DiagramFunction& f, const LinearModel& m, double amplitude, double t_end, int points,
                       int substeps = 20);

}  // namespace blocksim::design
