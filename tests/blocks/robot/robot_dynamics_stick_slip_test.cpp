// The robot plant's drive friction under solvers that locate events: joints stick exactly, break away at
// the drive's Coulomb limit, and a fixed-step run is the same to the bit as without stick/slip. Checked
// against closed forms of one joint of constant inertia (PUMA joint 1, vertical axis, the others locked) and
// against the gravity load of the library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/robot.hpp"
#include "tests/support/block_harness.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_helpers.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

using testing::column;
using testing::load_text;
using testing::TempDir;

const std::string kPuma = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";

// The first n joints of the PUMA with the others locked at 0, as the plant holds it (joints: n).
robot::RobotModel arm(int n) {
  return robot::reduced(robot::load_robot(kPuma), n, robot::VectorJ::Zero(6 - n));
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// A plant of `joints` joints driven by `tau` (a block named tau), logged every 1 ms as q1.., qd1.. .
std::string diagram(const std::string& method, int joints, const std::string& plant_params,
                    const std::string& tau_block, double t_end) {
  std::string labels;
  for (int i = 1; i <= joints; ++i) labels += "q" + std::to_string(i) + ", ";
  for (int i = 1; i <= joints; ++i) labels += "qd" + std::to_string(i) + (i < joints ? ", " : "");
  return "name: stick\nsolver: {method: " + method + ", t_end: " + std::to_string(t_end) +
         ", log_dt: 0.001, rtol: 1.0e-10, atol: 1.0e-12}\n"
         "blocks:\n"
         "  - " +
         tau_block +
         "\n"
         "  - {name: arm, type: robot_dynamics, params: {model: '" +
         kPuma + "', joints: " + std::to_string(joints) + ", ideal: true" + plant_params +
         "}}\n"
         "  - {name: both, type: mux, params: {inputs: 2}}\n"
         "  - {name: scope, type: scope, params: {file: s.csv, labels: [" +
         labels +
         "]}}\n"
         "  - {name: enc, type: terminator}\n  - {name: applied, type: terminator}\n"
         "connections:\n  - tau -> arm.tau\n  - arm.q -> both.u1\n  - arm.qd -> both.u2\n  - both -> scope\n"
         "  - arm.q_enc -> enc\n  - arm.tau_applied -> applied\n";
}

struct Logged {
  RunResult result;
  std::vector<double> t, q, qd;  // the logged rows of joint `joint`
};

Logged run(const std::string& text, int joint, const TempDir& dir) {
  auto d = load_text(dir, text);
  Context ctx(d);
  RunOptions opt;
  opt.record_events = true;
  Logged r;
  r.result = simulate(ctx, d->solver(), opt);
  r.t = column(ctx, "scope", "t");
  r.q = column(ctx, "scope", "q" + std::to_string(joint));
  r.qd = column(ctx, "scope", "qd" + std::to_string(joint));
  return r;
}

// The first logged row at or after t (the right limit of an event logged at t).
size_t last_row_at(const Logged& r, double t) {
  size_t i = 0;
  while (i + 1 < r.t.size() && r.t[i + 1] <= t) ++i;
  return i;
}

// Joint 1 coasting from qd0 with no torque: M qdd = -b qd - c (c = |G| Tc+, qd > 0) stops at
// t* = (M/b) ln(1 + b qd0 / c), at q* = M qd0 / b - (c/b) t*. It sticks there: no torque is applied.
TEST(RobotDynamicsStickSlip, ACoastingJointStopsAtTheClosedFormTimeAndStaysExactlyThere) {
  const robot::RobotModel m = arm(1);
  robot::Workspace ws;
  const double M = robot::inertia(m, ws, robot::VectorJ::Zero(1))(0, 0);
  const double b = m.jf[0].b_link, c = m.jf[0].tc_pos_link, qd0 = 1.0;
  ASSERT_GT(b, 0);
  ASSERT_GT(c, 0);
  const double t_stop = (M / b) * std::log(1 + b * qd0 / c), q_stop = M * qd0 / b - (c / b) * t_stop;
  for (const std::string method : {"dopri5", "bdf"}) {
    TempDir dir;
    const Logged r =
        run(diagram(method, 1, ", qd0: 1", "{name: tau, type: constant, params: {value: 0}}", 2 * t_stop), 1,
            dir);
    ASSERT_TRUE(r.result.ok) << r.result.message;
    ASSERT_EQ(r.result.events.size(), 1u) << method;
    const EventRecord& e = r.result.events[0];
    EXPECT_EQ(e.surface, 0);  // slipping positive, the rate falling to 0
    EXPECT_EQ(e.direction, -1);
    EXPECT_NEAR(e.t, t_stop, 1e-7 * t_stop) << method;
    const size_t at = last_row_at(r, e.t);
    EXPECT_NEAR(r.q[at], q_stop, 1e-8) << method;
    // From the event on: not a bit of motion.
    for (size_t i = at; i < r.t.size(); ++i) {
      ASSERT_TRUE(same_bits(r.q[i], r.q[at])) << method << " t=" << r.t[i];
      ASSERT_TRUE(same_bits(r.qd[i], 0.0)) << method << " t=" << r.t[i];
    }
    EXPECT_GT(r.t.back(), 1.9 * t_stop);
  }
}

// From rest, tau = a t: stuck (q and qd exactly as they started) until a t reaches |G| Tc+ at t_b; then it
// slips, M qdd + b qd = a (t - t_b), so qd(t_b + s) = (a/b) (s - (M/b) (1 - exp(-b s / M))).
TEST(RobotDynamicsStickSlip, ARampedTorqueBreaksAwayAtTheCoulombLimitThenSlips) {
  const robot::RobotModel m = arm(1);
  robot::Workspace ws;
  const double M = robot::inertia(m, ws, robot::VectorJ::Zero(1))(0, 0);
  const double b = m.jf[0].b_link, c = m.jf[0].tc_pos_link, a = 50.0;
  const double t_break = c / a, t_end = t_break + 0.3;
  const auto qd_at = [&](double t) {
    const double s = t - t_break;
    return (a / b) * (s - (M / b) * (1 - std::exp(-b * s / M)));
  };
  for (const std::string method : {"dopri5", "bdf"}) {
    TempDir dir;
    const Logged r =
        run(diagram(method, 1, ", q0: 0.25",
                    "{name: tau, type: ramp, params: {slope: " + std::to_string(a) + ", start: 0}}", t_end),
            1, dir);
    ASSERT_TRUE(r.result.ok) << r.result.message;
    ASSERT_EQ(r.result.events.size(), 1u) << method;
    const EventRecord& e = r.result.events[0];
    EXPECT_EQ(e.surface, 2);  // stuck, the holding torque reaching the limit
    EXPECT_EQ(e.direction, 1);
    EXPECT_NEAR(e.t, t_break, 1e-9) << method;
    for (size_t i = 0; i < r.t.size() && r.t[i] < e.t; ++i) {
      ASSERT_TRUE(same_bits(r.q[i], 0.25)) << method << " t=" << r.t[i];
      ASSERT_TRUE(same_bits(r.qd[i], 0.0)) << method << " t=" << r.t[i];
    }
    ASSERT_GT(r.t.back(), t_break + 0.29);
    EXPECT_NEAR(r.qd.back(), qd_at(r.t.back()), 1e-6 * qd_at(r.t.back())) << method;
    EXPECT_GT(r.q.back(), 0.25);
  }
}

// The shoulder (joint 2 of a 2-joint arm) at rest, unpowered, at a pose where gravity pulls with
// g2(q2) = target: the library's gravity load, solved for q2 by bisection on a bracket found by a scan.
double pose_where_gravity_is(const robot::RobotModel& m, double target) {
  robot::Workspace ws;
  const auto g2 = [&](double q2) {
    return robot::gravload(m, ws, robot::VectorJ(Eigen::Vector2d(0, q2)))(1);
  };
  const int kScan = 720;
  for (int k = 0; k < kScan; ++k) {
    double lo = -std::numbers::pi + 2 * std::numbers::pi * k / kScan, hi = lo + 2 * std::numbers::pi / kScan;
    if ((g2(lo) - target) * (g2(hi) - target) > 0) continue;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((g2(lo) - target) * (g2(mid) - target) <= 0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  }
  throw std::logic_error("gravity never reaches the target");
}

TEST(RobotDynamicsStickSlip, FrictionHoldsAJointAgainstGravityOnlyBelowItsLimit) {
  const robot::RobotModel m = arm(2);
  // With no torque applied the drive must hold -g2: within [|G| Tc-, |G| Tc+] it sticks.
  const double hi = m.jf[1].tc_pos_link, lo = m.jf[1].tc_neg_link;
  ASSERT_GT(hi, 0);
  ASSERT_LT(lo, 0);
  for (const std::string method : {"dopri5", "bdf"}) {
    {
      const double q2 = pose_where_gravity_is(m, -0.5 * hi);  // holding +0.5 hi
      TempDir dir;
      const Logged r = run(diagram(method, 2, ", q0: [0, " + std::to_string(q2) + "]",
                                   "{name: tau, type: constant, params: {value: [0, 0]}}", 1.0),
                           2, dir);
      ASSERT_TRUE(r.result.ok) << r.result.message;
      EXPECT_TRUE(r.result.events.empty()) << method;
      for (size_t i = 0; i < r.t.size(); ++i) {
        ASSERT_TRUE(same_bits(r.q[i], r.q[0])) << method << " t=" << r.t[i];
        ASSERT_TRUE(same_bits(r.qd[i], 0.0)) << method << " t=" << r.t[i];
      }
    }
    {
      const double q2 = pose_where_gravity_is(m, -2 * hi);  // would need 2 hi to hold: it falls forward
      TempDir dir;
      const Logged r = run(diagram(method, 2, ", q0: [0, " + std::to_string(q2) + "]",
                                   "{name: tau, type: constant, params: {value: [0, 0]}}", 0.2),
                           2, dir);
      ASSERT_TRUE(r.result.ok) << r.result.message;
      EXPECT_GT(r.qd[1], 0) << method;  // moving from the first step on
      EXPECT_GT(r.q.back() - r.q[0], 1e-4) << method;
    }
  }
}

// The shipped real-arm PID loop on rk4 (its own solver), with the plant's stick/slip on (the default) and
// off: the same rows to the bit, since fixed-step solvers take the same code path either way.
TEST(RobotDynamicsStickSlip, FixedStepRunsAreTheSameToTheBitWithOrWithoutStickSlip) {
  const std::string dir_src = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/puma560/real_arm/";
  std::string pid = testing::read_file(dir_src + "pid.yaml");
  std::string plant = testing::read_file(dir_src + "plant.yaml");
  const auto replace = [](std::string& s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  };
  replace(pid, "t_end: 10.0", "t_end: 2.0");
  replace(plant, "model: puma560", "model: '" + kPuma + "'");
  std::vector<std::vector<double>> rows[2];
  for (int off = 0; off < 2; ++off) {
    TempDir dir;
    std::string p = plant;
    if (off != 0)
      replace(p, "friction_scale: $friction_scale}", "friction_scale: $friction_scale, stick_slip: false}");
    dir.write("plant.yaml", p);
    for (const std::string method : {"rk4", "euler"}) {
      std::string d = pid;
      replace(d, "method: rk4", "method: " + method);
      auto diagram = load_text(dir, d, {}, "pid_" + method + ".yaml");
      Context ctx(diagram);
      const RunResult r = simulate(ctx, diagram->solver());
      ASSERT_TRUE(r.ok) << r.message;
      for (const char* label : {"q1", "q2", "q3"}) rows[off].push_back(column(ctx, "joints", label));
      for (const char* label : {"tau1", "tau2", "tau3"}) rows[off].push_back(column(ctx, "torque", label));
    }
  }
  ASSERT_EQ(rows[0].size(), rows[1].size());
  for (size_t c = 0; c < rows[0].size(); ++c) {
    ASSERT_EQ(rows[0][c].size(), rows[1][c].size());
    ASSERT_GT(rows[0][c].size(), 1000u);
    for (size_t i = 0; i < rows[0][c].size(); ++i)
      ASSERT_TRUE(same_bits(rows[0][c][i], rows[1][c][i])) << "column " << c << " row " << i;
  }
}

TEST(RobotDynamicsStickSlip, ThreeSurfacesPerJointOnlyWithFrictionAndStickSlip) {
  using testing::make_block;
  const std::string base = "{model: '" + kPuma + "', joints: 3";
  EXPECT_EQ(
      testing::BlockHarness(make_block("robot_dynamics", base + "}"), {3, 0}).block().num_zero_crossings(),
      9);
  EXPECT_EQ(testing::BlockHarness(make_block("robot_dynamics", base + ", stick_slip: false}"), {3, 0})
                .block()
                .num_zero_crossings(),
            0);
  EXPECT_EQ(testing::BlockHarness(make_block("robot_dynamics", base + ", friction: false}"), {3, 0})
                .block()
                .num_zero_crossings(),
            0);
}

// `blocksim run --events` names the plant block and the surface: joint 1's rate falling to 0 (surface 0).
TEST(RobotDynamicsStickSlip, TheEventsFileNamesThePlantAndItsSurface) {
  TempDir dir;
  const std::string path = dir.write(
      "coast.yaml", diagram("dopri5", 1, ", qd0: 1", "{name: tau, type: constant, params: {value: 0}}", 0.3));
  const auto r =
      testing::run_blocksim({"run", path, "--out", dir.file("out"), "--events", dir.file("ev.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string events = testing::read_file(dir.file("ev.csv"));
  EXPECT_EQ(events.rfind("t,block,surface,direction\n", 0), 0u) << events;
  EXPECT_NE(events.find(",arm,0,falling\n"), std::string::npos) << events;
  EXPECT_EQ(std::count(events.begin(), events.end(), '\n'), 2) << events;
}

}  // namespace
}  // namespace blocksim
