#pragma once
// Shared by the robot library tests: the shipped models and random joint states.
#include <random>
#include <vector>

#include "robot/robot.hpp"

namespace blocksim::robot::testing {

inline const RobotModel& puma560() {
  static const RobotModel m = load_robot(BLOCKSIM_SOURCE_DIR "/diagrams/robots/puma560.yaml");
  return m;
}
inline const RobotModel& puma560_paper() {
  static const RobotModel m = load_robot(BLOCKSIM_SOURCE_DIR "/diagrams/robots/puma560_paper.yaml");
  return m;
}

// Both shipped models and the reduced 3-joint arm.
inline std::vector<const RobotModel*> dynamics_models() {
  static const RobotModel arm3 = reduced(puma560(), 3, VectorJ::Zero(3));
  return {&puma560(), &puma560_paper(), &arm3};
}

inline VectorJ random_q(std::mt19937& rng, int n, double lo = -3.0, double hi = 3.0) {
  std::uniform_real_distribution<double> u(lo, hi);
  VectorJ q(n);
  for (int i = 0; i < n; ++i) q[i] = u(rng);
  return q;
}

}  // namespace blocksim::robot::testing
