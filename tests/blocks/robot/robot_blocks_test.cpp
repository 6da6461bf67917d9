// The robot blocks against the robot library and against each other: inverse dynamics followed by the plant's
// forward dynamics returns the acceleration put in; the gravity load holds the arm still; fk matches fkine.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "codegen/generated_models.hpp"
#include "robot/robot.hpp"
#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

const std::string kPuma = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";

// A library model as the robot blocks hold it: on the dynamics the build compiled for it (codegen/), so that
// block and library compute the same sums and can be compared bit for bit.
blocksim::robot::RobotModel as_blocks_hold_it(blocksim::robot::RobotModel m) {
  blocksim::codegen::use_generated_dynamics(m);
  return m;
}

TEST(RobotBlocks, InverseThenForwardDynamicsRoundTrip) {
  for (int n : {3, 6}) {
    const std::string params = "{model: '" + kPuma + "', joints: " + std::to_string(n) + "}";
    BlockHarness inv(make_block("robot_inverse_dynamics", params), {n, n, n});
    BlockHarness plant(make_block("robot_dynamics",
                                  "{model: '" + kPuma + "', joints: " + std::to_string(n) + ", ideal: true}"),
                       {n, 0});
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
  const std::string params = "{model: '" + kPuma + "', joints: 3, ideal: true}";
  BlockHarness plant(make_block("robot_dynamics", params), {3, 3});
  const auto model = as_blocks_hold_it(
      blocksim::robot::reduced(blocksim::robot::load_robot(kPuma), 3, blocksim::robot::VectorJ::Zero(3)));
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
  BlockHarness plant(make_block("robot_dynamics",
                                "{model: '" + kPuma + "', joints: 2, q0: [0.1, 0.2], qd0: 0.5, ideal: true}"),
                     {2, 0});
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
  const auto T = blocksim::robot::fkine(as_blocks_hold_it(blocksim::robot::load_robot(kPuma)),
                                        Eigen::Map<const Eigen::VectorXd>(q.data(), 6));
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(fk.output(0)[i], T(i, 3));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(fk.output(2)[4 * r + c], T(r, c));
  // The rotation vector rebuilds the rotation.
  const Eigen::Vector3d rv(fk.output(1)[0], fk.output(1)[1], fk.output(1)[2]);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
  EXPECT_LT((R - T.block<3, 3>(0, 0)).norm(), 1e-12);
}

TEST(RobotBlocks, PayloadAddsItsWeightToTheShoulderLoad) {
  // Arm stretched out horizontally at qz: a payload m at the tool adds m g (a2 + a3 ... horizontal reach) at
  // the shoulder; here checked as: more payload needs more holding torque, by exactly m g times the lever arm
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

// The PUMA's first three joints as the plant's library model (wrist locked at zero).
const blocksim::robot::RobotModel& puma3() {
  static const auto m = as_blocks_hold_it(
      blocksim::robot::reduced(blocksim::robot::load_robot(kPuma), 3, blocksim::robot::VectorJ::Zero(3)));
  return m;
}

// q'' of the library model for the torque tau at (q, qd).
blocksim::robot::VectorJ library_qdd(const blocksim::robot::RobotModel& m, const Eigen::Vector3d& q,
                                     const Eigen::Vector3d& qd, const Eigen::Vector3d& tau) {
  blocksim::robot::Workspace ws;
  blocksim::robot::VectorJ qdd;
  EXPECT_TRUE(blocksim::robot::fdyn(m, ws, q, qd, tau, qdd));
  return qdd;
}

// The drives saturate the command at the file's tau_max (97.6, 186.4, 89.4 N m on joints 1-3); the
// disturbance is added after the drive, unclamped; tau_applied reports the clamped command (without the
// disturbance).
TEST(RobotBlocks, DrivesSaturateTheCommandNotTheDisturbance) {
  BlockHarness plant(make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 3}"), {3, 3});
  ASSERT_EQ(plant.block().output_ports()[3].name, "tau_applied");
  plant.set_input(0, {500.0, -300.0, 50.0});  // over, under, inside the limits
  plant.set_input(1, {400.0, 0.0, -5.0});     // far over the limit on joint 1: not clamped
  const Eigen::Vector3d q(0.2, -0.5, 0.8), qd(0.3, -0.1, 0.2);
  for (int i = 0; i < 3; ++i) plant.x()[i] = q(i), plant.x()[3 + i] = qd(i);
  plant.outputs(0);
  EXPECT_EQ(plant.output(3), (std::vector<double>{97.6, -186.4, 50.0}));
  const auto xdot = plant.derivatives(0);
  const auto qdd = library_qdd(puma3(), q, qd, Eigen::Vector3d(97.6 + 400.0, -186.4, 50.0 - 5.0));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(xdot[3 + i], qdd(i), 1e-12) << i;
  // Exactly at the limit and just inside it: passed through.
  plant.set_input(0, {97.6, -186.4, -89.3});
  plant.outputs(0);
  EXPECT_EQ(plant.output(3), (std::vector<double>{97.6, -186.4, -89.3}));
}

// ideal: true applies the raw command, whatever its size, and reports it.
TEST(RobotBlocks, IdealPlantAppliesTheRawCommand) {
  BlockHarness plant(make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 3, ideal: true}"),
                     {3, 3});
  plant.set_input(0, {500.0, -300.0, 50.0});
  plant.set_input(1, {1.0, 2.0, 3.0});
  const Eigen::Vector3d q(0.2, -0.5, 0.8), qd(0.3, -0.1, 0.2);
  for (int i = 0; i < 3; ++i) plant.x()[i] = q(i), plant.x()[3 + i] = qd(i);
  plant.outputs(0);
  EXPECT_EQ(plant.output(3), (std::vector<double>{500.0, -300.0, 50.0}));
  EXPECT_EQ(plant.output(2), (std::vector<double>{0.2, -0.5, 0.8}));  // q_enc = q: no encoder either
  const auto xdot = plant.derivatives(0);
  const auto qdd = library_qdd(puma3(), q, qd, Eigen::Vector3d(501.0, -298.0, 53.0));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(xdot[3 + i], qdd(i)) << i;  // the same sum, the same bits
}

// q_enc: the nearest multiple of 2 pi / (counts |G|) with counts = 4000 and the file's G (-62.6111, 107.815,
// -53.7063 on joints 1-3).
TEST(RobotBlocks, EncoderRoundsToItsResolution) {
  BlockHarness plant(make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 3}"), {3, 0});
  const double G[] = {62.6111, 107.815, 53.7063};
  const double q[] = {0.123456789, -0.5, 1.0 + 1e-7};
  for (int i = 0; i < 3; ++i) plant.x()[i] = q[i];
  plant.outputs(0);
  const auto& q_enc = plant.output(2);
  EXPECT_EQ(plant.output(0), (std::vector<double>{q[0], q[1], q[2]}));  // q itself is exact
  for (int i = 0; i < 3; ++i) {
    const double r = 2 * std::numbers::pi / (4000 * G[i]);
    EXPECT_EQ(q_enc[static_cast<size_t>(i)], std::round(q[i] / r) * r) << i;
    EXPECT_LE(std::abs(q_enc[static_cast<size_t>(i)] - q[i]), r / 2) << i;
  }
  // By hand on joint 1: r = 2 pi / 250444.4 = 2.508814e-5 rad; 0.123456789 / r = 4920.92, so 4921 counts.
  EXPECT_NEAR(2 * std::numbers::pi / (4000 * G[0]), 2.508814e-5, 1e-11);
  EXPECT_NEAR(q_enc[0], 4921 * 2.508814e-5, 1e-7);  // within 1/250 of a count
  // An angle on the grid stays where it is.
  plant.x()[0] = 1000 * 2 * std::numbers::pi / (4000 * G[0]);
  plant.outputs(0);
  EXPECT_EQ(plant.output(2)[0], plant.x()[0]);
}

// friction_scale multiplies the plant's viscous and Coulomb friction: at a moving state with tau = 0,
// M q'' = -(C qd + g) - s F(qd), F from the robot library.
TEST(RobotBlocks, FrictionScaleScalesTheFrictionTorque) {
  namespace r = blocksim::robot;
  const Eigen::Vector3d q(0.2, -0.5, 0.8), qd(0.5, -0.3, 0.2);
  r::Workspace ws;
  const r::MatrixJ M = r::inertia(puma3(), ws, q);
  const r::VectorJ h = r::nonlinear(puma3(), ws, q, qd), F = r::friction(puma3(), qd);
  EXPECT_GT(F.cwiseAbs().minCoeff(), 0.1);  // a real friction torque on every joint
  for (const double s : {0.0, 1.0, 2.5}) {
    BlockHarness plant(make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 3, friction_scale: " +
                                                        std::to_string(s) + "}"),
                       {3, 0});
    for (int i = 0; i < 3; ++i) plant.x()[i] = q(i), plant.x()[3 + i] = qd(i);
    const auto xdot = plant.derivatives(0);
    const r::VectorJ expected = M.llt().solve(-h - s * F);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(xdot[3 + i], expected(i), 1e-9) << "s=" << s << " joint " << i;
  }
  try {
    make_block("robot_dynamics", "{model: '" + kPuma + "', friction_scale: -1}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction_scale"), std::string::npos) << e.what();
  }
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
