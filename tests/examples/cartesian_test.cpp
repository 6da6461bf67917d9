// The Cartesian variant of the real-arm study (diagrams/puma560/real_arm/cartesian_*.yaml): a step of the
// tool point through inverse kinematics, the sampled ISMC, the real plant and forward kinematics, checked
// against the arm's geometry (the robot library's fkine), not against numbers taken from a run.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/kinematics.hpp"
#include "robot/loader.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

std::string source(const std::string& rel) {
  return std::string(BLOCKSIM_SOURCE_DIR) + "/" + rel;
}

// The tool point of the PUMA 560 at q (6 joints).
Eigen::Vector3d tool_point(const robot::RobotModel& m, const Eigen::VectorXd& q) {
  return robot::fkine(m, q).block<3, 1>(0, 3);
}

// With the diagram's default gains: the reference is the target point throughout (the step is at t = 0), the
// IK turns it back into the joint angles it came from, the tool starts at its place at q = 0 and ends within
// 1 mm of the target (and stays there over the last second).
TEST(Cartesian, IsmcStepOfTheToolPointReachesTheTarget) {
  const robot::RobotModel arm = robot::load_robot(source("diagrams/robots/puma560.yaml"));
  Eigen::VectorXd q_start = Eigen::VectorXd::Zero(6), q_target = Eigen::VectorXd::Zero(6);
  q_target.head<3>() << 0.3, -0.3, -0.3;  // the move the diagram's target comes from (its header)
  const Eigen::Vector3d start = tool_point(arm, q_start), target = tool_point(arm, q_target);

  auto d = Diagram::load(source("diagrams/puma560/real_arm/cartesian_ismc.yaml"));
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "tool", "t");
  ASSERT_EQ(t.size(), 10001u);
  ASSERT_EQ(t.front(), 0.0);
  const char* axis[3] = {"x", "y", "z"};
  std::vector<double> p[3], ref[3];
  for (int k = 0; k < 3; ++k) {
    p[k] = testing::column(ctx, "tool", axis[k]);
    ref[k] = testing::column(ctx, "tool", std::string(axis[k]) + "_ref");
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(p[k].front(), start[k], 1e-9) << axis[k] << " at t = 0";
    EXPECT_NEAR(ref[k].front(), target[k], 1e-12) << axis[k] << "_ref at t = 0";
    EXPECT_NEAR(ref[k].back(), target[k], 1e-12) << axis[k] << "_ref at the end";
  }
  // The IK gives back the joint angles of the target (the joint references the controller follows).
  for (int j = 0; j < 3; ++j) {
    const auto qr = testing::column(ctx, "joints", "q" + std::to_string(j + 1) + "_ref");
    EXPECT_NEAR(qr.front(), q_target[j], 1e-9) << "q" << j + 1 << "_ref";
    EXPECT_NEAR(qr.back(), q_target[j], 1e-9) << "q" << j + 1 << "_ref";
  }
  auto distance = [&](size_t i) {
    return std::hypot(p[0][i] - target[0], p[1][i] - target[1], p[2][i] - target[2]);
  };
  EXPECT_LT(distance(t.size() - 1), 1e-3);
  double worst_last_second = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t.back() - 1.0) worst_last_second = std::max(worst_last_second, distance(i));
  EXPECT_LT(worst_last_second, 1e-3);
  // It did move: the target is centimetres from the start.
  EXPECT_GT((target - start).norm(), 0.1);
}

}  // namespace
}  // namespace blocksim
