#pragma once
// Small diagrams with known answers for the tuner tests, and reading what the tuner wrote.
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {

// A unit mass under PD control of a unit step at t = 0: x'' + kd x' + kp x = kp. The error e = 1 - x obeys
// e'' + kd e' + kp e = 0, e(0) = 1, e'(0) = 0, so ISE = integral e^2 dt = (kd^2 + kp) / (2 kp kd) (the
// textbook (1 + 4 zeta^2) / (4 zeta wn) with wn^2 = kp, 2 zeta wn = kd). For fixed kp it is least at kd =
// sqrt(kp), where it is 1/sqrt(kp); over kp in [1, 25] the optimum is kp = 25, kd = 5, ISE = 0.2.
inline double pd_ise(double kp, double kd) {
  return (kd * kd + kp) / (2 * kp * kd);
}

// `dt` sets the cost of one run (the resume test wants runs slow enough to be killed in the middle).
std::string pd_diagram(double dt = 0.005, double t_end = 10.0);

// x' = a x + 1, x(0) = 0: for a > 0 it grows like e^(a t); past a ~ 142 over 5 s it overflows to inf and the
// engine stops the run (NaN/Inf). For a < 0, x -> -1/a.
std::string unstable_diagram();

// y = (c - 1)^2 + 0 * sqrt(2 - c): NaN (a failed run) for c > 2, least at c = 1 (where y = 0).
std::string nan_region_diagram();

// The spec of the PD tuning (kp in [1, 25], kd in [0.5, 20] log scale, `metric` (ISE) of x against the r
// column).
std::string pd_spec(const std::string& diagram_file, int particles, int iterations, int seed = 3,
                    const std::string& extra = "", const std::string& metric = "ise");

// The PD tuning written into `dir`: pd.yaml (pd_diagram()) and tune.yaml (pd_spec of it); the spec's path.
std::string write_pd_tuning(const TempDir& dir, int particles, int iterations, int seed = 3);

// The numeric column `name` of a CSV file written by the tuner.
std::vector<double> csv_column(const std::string& path, const std::string& name);

// The iteration count in a checkpoint file ("state iteration N"), or -1 if it does not exist yet.
long checkpoint_iteration(const std::string& path);

}  // namespace blocksim::testing
