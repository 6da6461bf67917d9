// The plant's partials (Block::partials, for bdf and adams) against central differences of its own outputs
// and derivatives, and a bdf run on them against one on CVODE's difference quotients.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "robot/robot.hpp"
#include "scheduler/context.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

const std::string kPuma = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";

// Joint angles on whole encoder counts, so that a difference step of 1e-6 rad stays half a count (>= 1.2e-5
// rad) away from where the encoder's rounding steps: the encoder reading is then flat in the step, as its
// zero partials say.
double on_a_count(double q, double resolution) {
  return std::round(q / resolution) * resolution;
}

TEST(RobotDynamicsPartials, MatchCentralDifferencesWithDriveLimitsAndEncoders) {
  BlockHarness plant(make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 3, stick_slip: false}"),
                     {3, 3});
  ASSERT_TRUE(plant.block().provides_partials());
  const robot::RobotModel model = robot::load_robot(kPuma);
  const double q[] = {0.2, -0.5, 0.8}, qd[] = {0.3, -0.4, 0.5};
  for (int i = 0; i < 3; ++i) {
    const double res = robot::encoder_resolution(model.links[static_cast<size_t>(i)]);
    ASSERT_GT(res, 0) << "the PUMA file has encoders";
    plant.x()[static_cast<size_t>(i)] = on_a_count(q[i], res);
    plant.x()[static_cast<size_t>(3 + i)] = qd[i];
  }
  // Joint 2's command is past its drive's 186.4 N m: saturated, it passes no change of the command.
  plant.set_input(0, {20, 500, -10});
  plant.set_input(1, {1, -2, 3});
  testing::expect_partials_match_central_differences(plant, 0, 1e-6, 1e-7);
  Partials& d = plant.partials(0);
  EXPECT_EQ(d.dy_du(3, 0)(1, 1), 0);  // the saturated drive
  EXPECT_EQ(d.dy_du(3, 0)(0, 0), 1);
  EXPECT_EQ(d.dy_dx(2)(0, 0), 0);  // the encoder's reading is flat between counts
}

TEST(RobotDynamicsPartials, IdealAndFrictionlessArmsToo) {
  BlockHarness plant(
      make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 6, ideal: true, friction: false}"),
      {6, 6});
  const double state[] = {0.1, -0.7, 0.4, 0.9, -0.3, 0.2, 0.5, -0.2, 0.1, 1.5, -0.8, 0.6};
  for (int k = 0; k < 12; ++k) plant.x()[static_cast<size_t>(k)] = state[k];
  plant.set_input(0, {5, -30, 12, 1, -0.5, 0.2});
  testing::expect_partials_match_central_differences(plant, 0, 1e-6, 1e-7);
}

// Stick-slip holds joints by modes: each choice is another system, so the block leaves the Jacobian to CVODE.
TEST(RobotDynamicsPartials, NoneWithStickSlip) {
  BlockHarness plant(make_block("robot_dynamics", "{model: '" + kPuma + "', joints: 3}"), {3, 3});
  EXPECT_FALSE(plant.block().provides_partials());
}

// The arm without friction falling under gravity from rest, its base pushed round by 10 N m, bdf: on the
// plant's partials and on difference quotients the runs agree to within the tolerances (an exact Jacobian
// changes how Newton gets there, not where).
TEST(RobotDynamicsPartials, BdfOnThePartialsAgreesWithDifferenceQuotients) {
  const auto diagram = [](const std::string& jacobian) {
    return "name: fall\nsolver: {method: bdf, t_end: 1.0, log_dt: 0.01, rtol: 1e-8, atol: 1e-10" + jacobian +
           "}\nblocks:\n"
           "  - {name: arm, type: robot_dynamics, params: {model: '" +
           kPuma +
           "', joints: 3, friction: false, q0: [0.1, 0.2, -0.3]}}\n"
           "  - {name: push, type: constant, params: {value: [10, 0, 0]}}\n"
           "  - {name: scope, type: scope, params: {file: q.csv, labels: [q1, q2, q3]}}\n"
           "connections: [push -> arm.tau, arm.q -> scope]\n";
  };
  testing::TempDir dir;
  const auto exact = testing::load_text(dir, diagram(""), {}, "exact.yaml");
  const auto dq = testing::load_text(dir, diagram(", jacobian: dq"), {}, "dq.yaml");
  Context a(exact), b(dq);
  const RunResult ra = simulate(a, exact->solver()), rb = simulate(b, dq->solver());
  ASSERT_TRUE(ra.ok) << ra.message;
  ASSERT_TRUE(rb.ok) << rb.message;
  EXPECT_EQ(ra.stats.jacobian, "blocks") << ra.stats.jacobian_note;
  EXPECT_EQ(rb.stats.jacobian, "difference_quotients");
  EXPECT_EQ(ra.stats.dq_evaluations, 0);
  for (const char* label : {"q1", "q2", "q3"}) {
    const auto ya = testing::column(a, "scope", label), yb = testing::column(b, "scope", label);
    ASSERT_EQ(ya.size(), yb.size());
    ASSERT_EQ(ya.size(), 101u);
    double worst = 0;
    for (size_t k = 0; k < ya.size(); ++k) worst = std::max(worst, std::abs(ya[k] - yb[k]));
    EXPECT_LT(worst, 1e-6) << label;
    EXPECT_GT(std::abs(ya.back() - ya.front()), 0.01) << label << ": the arm moves";
  }
}

}  // namespace
}  // namespace blocksim
