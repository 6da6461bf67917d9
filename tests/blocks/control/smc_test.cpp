// smc: reaching time and sliding phase on a one-link arm with an exact controller model, against the closed
// forms derived below; the steady offset a boundary layer leaves under a constant disturbance.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/blocks/control/control_test_helpers.hpp"
#include "util/input_error.hpp"

namespace blocksim::testing {
namespace {

testing::MadeBlock one_link_smc(const TempDir& dir, const std::string& gains) {
  return make_block("smc", "{model: '" + dir.file("one_link.yaml") + "', output_s: true, " + gains + "}");
}
// The plant: the same robot file (written first, then read by both).
robot::RobotModel one_link_plant(const TempDir& dir) {
  return robot::load_robot(dir.write("one_link.yaml", kOneLinkYaml));
}

// With the exact model (the plant is the same robot file), the plant gives M q'' = M v - K sw(s) for
// v = q_d'' - Lambda de, so ds/dt = e'' + Lambda de = -M^-1 K sw(s). For one joint M is the constant
// 0.275 kg m^2, and with sw = sign (phi = 0) |s| falls at exactly eta = K / M (the paper's eq. 27 with its
// sign fixed: s ds/dt = -eta |s|):
//   s(t) = s(0) + sign(-s(0)) eta t  until  t_r = |s(0)| / eta = M |s(0)| / K,
// after which s stays at 0 up to the chattering of the integration: sign flips inside a step, so |s| stays
// within eta h. A step of 1 rad from rest: e(0) = -1, de(0) = 0, s(0) = -Lambda.
TEST(Smc, ReachesTheSurfaceAtTheClosedFormTime) {
  TempDir dir;
  const double lambda = 2, K = 5, h = 1e-4;
  const robot::RobotModel plant = one_link_plant(dir);
  ArmLoop loop(one_link_smc(dir, "lambda: 2, k: 5, phi: 0"), plant);
  loop.ref[0] = 1.0;
  const double eta = K / kOneLinkInertia, s0 = -lambda, t_reach = std::abs(s0) / eta;  // 0.11 s
  EXPECT_DOUBLE_EQ(loop.output(1)[0], s0);
  double worst_reaching = 0, worst_sliding = 0;
  loop.run(1.0, h, [&](ArmLoop& l) {
    const double s = l.output(1)[0];
    if (l.t < t_reach - h) worst_reaching = std::max(worst_reaching, std::abs(s - (s0 + eta * l.t)));
    if (l.t > t_reach + h) worst_sliding = std::max(worst_sliding, std::abs(s));
  });
  EXPECT_LT(worst_reaching, 1e-9);
  EXPECT_LE(worst_sliding, eta * h);
}

// On the surface de = -Lambda e + s with |s| <= delta, so |e(t) - e(t1) exp(-Lambda (t - t1))| <= delta /
// Lambda. With a boundary layer phi > 0 the surface is reached exponentially (inside the layer
// ds/dt = -K s / (M phi)), so delta is tiny a few layer time constants after reaching.
TEST(Smc, ErrorDecaysAsExpMinusLambdaTOnTheSurface) {
  TempDir dir;
  const double lambda = 3, h = 1e-3;
  const robot::RobotModel plant = one_link_plant(dir);
  ArmLoop loop(one_link_smc(dir, "lambda: 3, k: 20, phi: 0.05"), plant);
  loop.ref[0] = 1.0;
  loop.run(0.5, h);  // reach: |s0| = 3 at 20 / 0.275 per s, then tau_layer = 0.275 * 0.05 / 20 < 1 ms
  const double t1 = loop.t, e1 = loop.q[0] - 1.0;
  ASSERT_LT(std::abs(loop.output(1)[0]), 1e-6);
  ASSERT_LT(e1, -0.05);  // still far from the target: the decay is measurable
  double worst = 0, delta = 0;
  loop.run(2.0, h, [&](ArmLoop& l) {
    delta = std::max(delta, std::abs(l.output(1)[0]));
    worst = std::max(worst, std::abs((l.q[0] - 1.0) - e1 * std::exp(-lambda * (l.t - t1))));
  });
  EXPECT_LT(delta, 1e-6);
  EXPECT_LE(worst, delta / lambda + 1e-9);
}

// A constant torque d on the plant that the controller does not know: M ds/dt = -K sat(s/phi) + d, so s
// settles at s = phi d / K inside the layer (if phi d / K < phi, i.e. K > d), and de + Lambda e = s leaves
// the steady error e = phi d / (K Lambda). d = 1 N m, phi = 0.1, K = 5, Lambda = 2: s = 0.02, e = 0.01 rad.
TEST(Smc, BoundaryLayerLeavesOffsetUnderConstantDisturbance) {
  TempDir dir;
  const double d = 1, phi = 0.1, K = 5, lambda = 2;
  const robot::RobotModel plant = one_link_plant(dir);
  ArmLoop loop(one_link_smc(dir, "lambda: 2, k: 5, phi: 0.1"), plant);
  loop.ref[0] = 1.0;
  loop.dist[0] = d;
  loop.run(12.0, 1e-3);
  EXPECT_NEAR(loop.output(1)[0], phi * d / K, 1e-8);
  EXPECT_NEAR(loop.q[0] - 1.0, phi * d / (K * lambda), 1e-7);
}

// The equivalent control is the model's inverse dynamics: at the reference with the arm at rest (e = de = 0,
// s = 0) tau = g(q) = 4.905 cos q; with de != 0 it adds M (-Lambda de) + friction and -K sign(s).
TEST(Smc, TorqueMatchesHandComputedControlLaw) {
  TempDir dir;
  one_link_plant(dir);
  BlockHarness h(one_link_smc(dir, "lambda: 4, k: 2, phi: 0"), {1, 1, 1, 1, 1});
  const double q = 0.7;
  h.set_input(0, {q});    // ref
  h.set_input(1, {0.0});  // ref_d
  h.set_input(2, {0.0});  // ref_dd
  h.set_input(3, {q});    // q
  h.set_input(4, {0.0});  // qd
  EXPECT_NEAR(h.outputs(0)[0], kOneLinkGravity * std::cos(q), 1e-12);
  EXPECT_EQ(h.output(1)[0], 0.0);
  h.set_input(4, {0.5});  // de = 0.5, s = 0.5 > 0
  const double expected =
      kOneLinkInertia * (-4 * 0.5) + 0.1 * 0.5 + 0.5 + kOneLinkGravity * std::cos(q) - 2.0;
  EXPECT_NEAR(h.outputs(0)[0], expected, 1e-12);
  EXPECT_DOUBLE_EQ(h.output(1)[0], 0.5);
}

TEST(Smc, ModelParametersAreChecked) {
  TempDir dir;
  const std::string file = dir.write("one_link.yaml", kOneLinkYaml);
  // Two joints wired, the robot has one.
  EXPECT_THROW(BlockHarness(make_block("smc", "{model: '" + file + "', lambda: 1, k: 1}"), {2, 0, 0, 2, 2}),
               InputError);
  EXPECT_THROW(BlockHarness(make_block("smc", "{model: '" + file + "', lambda: 0, k: 1}"), {1, 0, 0, 1, 1}),
               InputError);
  EXPECT_THROW(
      BlockHarness(make_block("smc", "{model: '" + file + "', lambda: [1, 2], k: 1}"), {1, 0, 0, 1, 1}),
      InputError);
  EXPECT_THROW(make_block("smc", "{lambda: 1, k: 1}"), InputError);  // model is required
  // Three PUMA joints lock three: one angle for all, or three, but not two.
  const std::string puma = puma560_path();
  EXPECT_NO_THROW(BlockHarness(make_block("smc", "{model: '" + puma + "', lambda: 1, k: 1, locked: 0.3}"),
                               {3, 0, 0, 3, 3}));
  EXPECT_THROW(BlockHarness(make_block("smc", "{model: '" + puma + "', lambda: 1, k: 1, locked: [0, 0]}"),
                            {3, 0, 0, 3, 3}),
               InputError);
  // joints fixes the widths: 3 joints but 2-wide inputs.
  EXPECT_THROW(
      BlockHarness(make_block("smc", "{model: '" + puma + "', joints: 3, lambda: 1, k: 1}"), {2, 0, 0, 2, 2}),
      InputError);
}

TEST(Smc, OutputSOnlyWhenAskedFor) {
  TempDir dir;
  const std::string file = dir.write("one_link.yaml", kOneLinkYaml);
  EXPECT_EQ(make_block("smc", "{model: '" + file + "', lambda: 1, k: 1}")->output_ports().size(), 1u);
  EXPECT_EQ(
      make_block("smc", "{model: '" + file + "', lambda: 1, k: 1, output_s: true}")->output_ports().size(),
      2u);
}

}  // namespace
}  // namespace blocksim::testing
