#pragma once
// A linear state-space model of a diagram between named points (`blocksim linearize`), continuous
// (x' = A x + B u, y = C x + D u) or sampled (x[k+1] = A x[k] + B u[k], sample_time > 0).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace blocksim::design {

struct LinearModel {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> states, inputs, outputs;
  double sample_time = 0;  // 0: continuous
  double t = 0;            // the operating point's time
  std::string method;      // "exact" (the blocks' partials) or "central differences"
  std::string method_note; // why not exact; the step of the differences
  long long evaluations = 0;  // diagram evaluations it took
};

// The model as YAML (the linearize file format, README "Control design").
std::string to_yaml(const LinearModel& m);
// The same matrices as text a user pastes into NumPy (`np.array([[…]])`) or MATLAB (`[… ; …]`).
std::string to_numpy(const LinearModel& m);
std::string to_matlab(const LinearModel& m);

}  // namespace blocksim::design
