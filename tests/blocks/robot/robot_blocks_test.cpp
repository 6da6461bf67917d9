// The robot blocks against the robot library and against each other: inverse dynamics followed by the plant's
// forward dynamics returns the acceleration put in; the gravity load holds the arm still; fk matches fkine.
#include <gtest/gtest.h>

#include "robot/robot.hpp"
#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

const std::string kPuma = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";

TEST(RobotBlocks, InverseThenForwardDynamicsRoundTrip) {
  for (int n : {3, 6}) {
    const std::string params = "{model: '" + kPuma + "', joints: " + std::to_string(n) + "}";
    BlockHarness inv(make_block("robot_inverse_dynamics", params), {n, n, n});
    BlockHarness plant(make_block("robot_dynamics", params), {n, 0});
    std::vector<double> q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q[i] = 0.3 * (i + 1) - 0.7, qd[i] = 0.2 * i - 0.4, qdd[i] = 1.5 - 0.5 * i;
    inv.set_input(0, q), inv.set_input(1, qd), inv.set_input(2, qdd);
    const std::vector<double> tau = inv.outputs(0);
    plant.set_input(0, tau);
    for (int i = 0; i < n; ++i) plant.x()[i] = q[i], plant.x()[n + i] = qd[i];
    const auto xdot = plant.derivatives(0);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(xdot[i], qd[i], 1e-15);
      EXPECT_NEAR(xdot[n + i], qdd[i], 1e-9) << "n=" << n << " joint " << i;
    }
  }
}

TEST(RobotBlocks, GravityLoadHoldsTheArmStill) {
  const std::string params = "{model: '" + kPuma + "', joints: 3}";
  BlockHarness plant(make_block("robot_dynamics", params), {3, 3});
  const auto model = blocksim::robot::reduced(blocksim::robot::load_robot(kPuma), 3, blocksim::robot::VectorJ::Zero(3));
  blocksim::robot::Workspace ws;
  const Eigen::Vector3d q(0.2, -0.5, 0.8);
  const blocksim::robot::VectorJ g = blocksim::robot::gravload(model, ws, q);
  // tau + tau_dist = g: half through each input, to check they add.
  plant.set_input(0, {g(0) / 2, g(1) / 2, g(2) / 2});
  plant.set_input(1, {g(0) / 2, g(1) / 2, g(2) / 2});
  for (int i = 0; i < 3; ++i) plant.x()[i] = q(i);
  const auto xdot = plant.derivatives(0);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(xdot[i], 0.0, 1e-10);
  EXPECT_GT(std::abs(g(1)), 10.0);  // the shoulder really carries a load at this pose
}

TEST(RobotBlocks, InitialStateAndOutputs) {
  BlockHarness plant(make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 2, q0: [0.1, 0.2], qd0: 0.5}"), {2, 0});
  EXPECT_EQ(plant.x(), (std::vector<double>{0.1, 0.2, 0.5, 0.5}));
  plant.outputs(0);
  EXPECT_EQ(plant.output(0), (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(plant.output(1), (std::vector<double>{0.5, 0.5}));
}

TEST(RobotBlocks, ForwardKinematicsMatchesTheLibrary) {
  BlockHarness fk(make_block("robot_fk", "{model: '" + kPuma + "'}"), {6});
  const std::vector<double> q{0.1, -0.4, 0.7, 0.2, -0.3, 0.5};
  fk.set_input(0, q);
  fk.outputs(0);
  const auto T = blocksim::robot::fkine(blocksim::robot::load_robot(kPuma), Eigen::Map<const Eigen::VectorXd>(q.data(), 6));
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(fk.output(0)[i], T(i, 3));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(fk.output(2)[4 * r + c], T(r, c));
  // The rotation vector rebuilds the rotation.
  const Eigen::Vector3d rv(fk.output(1)[0], fk.output(1)[1], fk.output(1)[2]);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
  EXPECT_LT((R - T.block<3, 3>(0, 0)).norm(), 1e-12);
}

TEST(RobotBlocks, PayloadAddsItsWeightToTheShoulderLoad) {
  // Arm stretched out horizontally at qz: a payload m at the tool adds m g (a2 + a3 ... horizontal reach) at the
  // shoulder; here checked as: more payload needs more holding torque, by exactly m g times the lever arm
  // read from fkine (the tool's horizontal distance from the shoulder axis).
  const std::string base = "{model: '" + kPuma + "', joints: 3";
  BlockHarness light(make_block("robot_inverse_dynamics", base + "}"), {3, 3, 3});
  BlockHarness heavy(make_block("robot_inverse_dynamics", base + ", payload: 2.0}"), {3, 3, 3});
  const auto l = light.outputs(0), h = heavy.outputs(0);
  const auto model = blocksim::robot::load_robot(kPuma);
  const auto T = blocksim::robot::fkine(model, Eigen::VectorXd::Zero(6));
  const double lever = T(0, 3);  // at q = 0 the shoulder axis passes through the base z axis's x = 0 plane
  EXPECT_NEAR(std::abs(h[1] - l[1]), 2.0 * 9.81 * lever, 1e-6);
}

TEST(RobotBlocks, UnknownRobotNameSuggestsOne) {
  try {
    make_block("robot_dynamics", "{model: puma650}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no robot file 'puma650'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blocksim
