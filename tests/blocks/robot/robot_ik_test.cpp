// robot_ik: the block's answer put back through the library's fkine reproduces the target.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/robot.hpp"
#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

const std::string kPuma = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";

std::vector<double> row_major(const robot::Pose& T) {
  std::vector<double> v;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) v.push_back(T(r, c));
  return v;
}

TEST(RobotIkBlock, PoseTargetUsesTheChosenBranch) {
  const robot::RobotModel m = robot::load_robot(kPuma);
  robot::VectorJ q(6);
  q << 0.3, 0.6, -0.9, 0.4, 0.7, -0.2;
  const robot::Pose T = robot::fkine(m, q);
  for (const char* cfg : {"lun", "rdf"}) {
    BlockHarness ik(make_block("robot_ik", "{model: '" + kPuma + "', config: " + cfg + "}"), {16});
    ik.set_input(0, row_major(T));
    const auto out = ik.outputs(0);
    ASSERT_EQ(out.size(), 6u);
    const robot::VectorJ qs = Eigen::Map<const Eigen::VectorXd>(out.data(), 6);
    EXPECT_LT((robot::fkine(m, qs) - T).cwiseAbs().maxCoeff(), 1e-9) << cfg;
    robot::PumaConfig pc;
    robot::parse_puma_config(cfg, pc);
    EXPECT_LT((qs - robot::ikine_puma(m, T, pc).q).cwiseAbs().maxCoeff(), 1e-15) << cfg;
  }
}

TEST(RobotIkBlock, PositionTargetForThreeJoints) {
  BlockHarness ik(make_block("robot_ik", "{model: '" + kPuma + "', joints: 3, q0: [0.1, 0.5, -0.5]}"), {3});
  const robot::RobotModel arm3 = robot::reduced(robot::load_robot(kPuma), 3, robot::VectorJ::Zero(3));
  const Eigen::Vector3d q(0.2, 0.7, -0.8);
  const robot::Pose T = robot::fkine(arm3, q);
  ik.set_input(0, {T(0, 3), T(1, 3), T(2, 3)});
  const auto out = ik.outputs(0);
  const robot::Pose back = robot::fkine(arm3, Eigen::Map<const Eigen::VectorXd>(out.data(), 3));
  EXPECT_LT((back.topRightCorner<3, 1>() - T.topRightCorner<3, 1>()).norm(), 1e-9);
}

TEST(RobotIkBlock, UnreachableTargetGivesNaN) {
  BlockHarness ik(make_block("robot_ik", "{model: '" + kPuma + "'}"), {16});
  robot::Pose T = robot::Pose::Identity();
  T(0, 3) = 3.0;
  ik.set_input(0, row_major(T));
  for (double v : ik.outputs(0)) EXPECT_TRUE(std::isnan(v));
}

TEST(RobotIkBlock, BadWidthAndConfigAreInputErrors) {
  EXPECT_THROW(BlockHarness(make_block("robot_ik", "{model: '" + kPuma + "'}"), {6}), InputError);
  EXPECT_THROW(make_block("robot_ik", "{model: '" + kPuma + "', config: lux}"), InputError);
  EXPECT_THROW(make_block("robot_ik", "{model: '" + kPuma + "', q0: [1, 2]}"), InputError);
}

}  // namespace
}  // namespace blocksim
