// ismc: zero steady-state error under a constant disturbance that leaves smc (same boundary layer) with the
// offset phi d / (K Lambda); the critically damped sliding phase; the integral state.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/blocks/control/control_test_helpers.hpp"

namespace blocksim::testing {
namespace {

testing::MadeBlock one_link(const TempDir& dir, const std::string& type, const std::string& gains) {
  const std::string file = dir.write("one_link.yaml", kOneLinkYaml);
  return make_block(type, "{model: '" + file + "', output_s: true, " + gains + "}");
}

// Constant torque d on the plant, unknown to the controllers. Both give M ds/dt = -K sat(s/phi) + d, so s
// settles at phi d / K (0.02 here). For smc that is de + Lambda e, leaving e = phi d / (K Lambda) = 0.01 rad.
// For ismc s = de + 2 Lambda e + Lambda^2 int e: a constant s is absorbed by int e = s / Lambda^2, while
// e'' + 2 Lambda e' + Lambda^2 e = ds/dt -> 0 drives e to 0 (critically damped, (1 + Lambda t) exp(-Lambda
// t)).
TEST(Ismc, HoldsZeroSteadyErrorWhereSmcKeepsAnOffset) {
  TempDir dir;
  const double d = 1, phi = 0.1, K = 5, lambda = 2;
  const robot::RobotModel plant = robot::load_robot(dir.write("one_link.yaml", kOneLinkYaml));
  const std::string gains = "lambda: 2, k: 5, phi: 0.1";
  ArmLoop smc(one_link(dir, "smc", gains), plant), ismc(one_link(dir, "ismc", gains), plant);
  for (ArmLoop* l : {&smc, &ismc}) {
    l->ref[0] = 1.0;
    l->dist[0] = d;
    l->run(15.0, 1e-3);
  }
  const double offset = phi * d / (K * lambda);
  EXPECT_NEAR(smc.q[0] - 1.0, offset, 1e-7);
  EXPECT_LT(std::abs(ismc.q[0] - 1.0), 1e-6);
  EXPECT_LT(std::abs(ismc.q[0] - 1.0), offset / 1000);  // the visible difference the paper's Fig. 4 is about
  EXPECT_NEAR(ismc.output(1)[0], phi * d / K, 1e-8);    // s still sits off zero inside the layer...
  EXPECT_NEAR(ismc.xc[0], phi * d / K / (lambda * lambda), 1e-7);  // ...held by the integral
}

// Exact model, no disturbance, phi = 0 (sign): s(0) = 2 Lambda e(0) is reached in M |s(0)| / K as for smc,
// then e follows e'' + 2 Lambda e' + Lambda^2 e = 0 from the state it has at reaching.
TEST(Ismc, SlidingPhaseIsCriticallyDamped) {
  TempDir dir;
  const double lambda = 2, K = 10, h = 1e-4;
  const robot::RobotModel plant = robot::load_robot(dir.write("one_link.yaml", kOneLinkYaml));
  ArmLoop loop(one_link(dir, "ismc", "lambda: 2, k: 10, phi: 0"), plant);
  loop.ref[0] = 1.0;
  const double s0 = 2 * lambda * -1.0, t_reach = kOneLinkInertia * std::abs(s0) / K;  // 0.11 s
  EXPECT_DOUBLE_EQ(loop.output(1)[0], s0);
  loop.run(t_reach + 10 * h, h);
  EXPECT_LE(std::abs(loop.output(1)[0]), K / kOneLinkInertia * h);
  // From (t1, e1, de1): e = (e1 + (de1 + Lambda e1)(t - t1)) exp(-Lambda (t - t1)).
  const double t1 = loop.t, e1 = loop.q[0] - 1.0, de1 = loop.qd[0];
  double worst = 0;
  loop.run(3.0, h, [&](ArmLoop& l) {
    const double tau = l.t - t1;
    worst = std::max(worst,
                     std::abs((l.q[0] - 1.0) - (e1 + (de1 + lambda * e1) * tau) * std::exp(-lambda * tau)));
  });
  // Deviations of s from s(t1) within the band |s| <= delta = eta h drive e through p / (p + Lambda)^2 (since
  // E = p S / (p + Lambda)^2), whose impulse response (1 - Lambda t) exp(-Lambda t) has L1 norm 2 / (e
  // Lambda): |e - closed form| <= 2 delta * 2 / (e Lambda).
  const double delta = K / kOneLinkInertia * h;
  EXPECT_LT(worst, 2 * delta * 2 / (std::exp(1.0) * lambda));
}

TEST(Ismc, IntegralStateIntegratesTheError) {
  TempDir dir;
  BlockHarness h(one_link(dir, "ismc", "lambda: 3, k: 0"), {1, 0, 0, 1, 1});
  ASSERT_EQ(h.block().num_continuous_states(), 1);
  h.set_input(0, {1.0});   // ref
  h.set_input(3, {0.25});  // q
  h.set_input(4, {0.5});   // qd
  h.x() = {0.2};
  h.outputs(0);
  EXPECT_DOUBLE_EQ(h.output(1)[0], 0.5 + 2 * 3 * -0.75 + 9 * 0.2);  // de + 2 L e + L^2 int e
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], -0.75);
}

// start_on_surface: the integral starts where s(0) = 0, so there is no reaching phase. With the exact model
// and sign switching, e follows the surface's critically damped law from t = 0: e0 (1 + Lambda t)
// exp(-Lambda t) for a step, which never changes sign (no overshoot); from 0 the same gains overshoot.
TEST(Ismc, StartOnSurfaceRemovesTheReachingPhaseAndTheOvershoot) {
  TempDir dir;
  const double lambda = 2, h = 1e-4;
  const robot::RobotModel plant = robot::load_robot(dir.write("one_link.yaml", kOneLinkYaml));
  ArmLoop on(one_link(dir, "ismc", "lambda: 2, k: 10, phi: 0, start_on_surface: true"), plant);
  ArmLoop off(one_link(dir, "ismc", "lambda: 2, k: 10, phi: 0"), plant);
  for (ArmLoop* l : {&on, &off}) l->ref[0] = 1.0;
  EXPECT_TRUE(on.start());
  EXPECT_FALSE(off.start());
  EXPECT_DOUBLE_EQ(on.xc[0], -(2 * lambda * -1.0) / (lambda * lambda));  // -(de + 2 L e) / L^2 = 1
  EXPECT_DOUBLE_EQ(on.output(1)[0], 0.0);
  EXPECT_DOUBLE_EQ(off.output(1)[0], 2 * lambda * -1.0);
  double worst = 0, peak_on = 0, peak_off = 0;
  const double delta = 10 / kOneLinkInertia * h;  // |s| stays within the switching band, as above
  on.run(4.0, h, [&](ArmLoop& l) {
    worst = std::max(worst, std::abs((l.q[0] - 1.0) - -1.0 * (1 + lambda * l.t) * std::exp(-lambda * l.t)));
    peak_on = std::max(peak_on, l.q[0]);
  });
  off.run(4.0, h, [&](ArmLoop& l) { peak_off = std::max(peak_off, l.q[0]); });
  EXPECT_LT(worst, 2 * delta * 2 / (std::exp(1.0) * lambda));
  EXPECT_LE(peak_on, 1.0 + 2 * delta * 2 / (std::exp(1.0) * lambda));
  EXPECT_GT(peak_off, 1.01);  // the wound-up integral unwinds through an overshoot
}

TEST(Ismc, StartSetsTheIntegralFromTheInputs) {
  TempDir dir;
  BlockHarness h(one_link(dir, "ismc", "lambda: 3, k: 0, start_on_surface: true"), {1, 0, 0, 1, 1});
  h.set_input(0, {1.0});   // ref
  h.set_input(3, {0.25});  // q
  h.set_input(4, {0.5});   // qd
  ASSERT_TRUE(h.start(0));
  EXPECT_DOUBLE_EQ(h.x()[0], -(0.5 + 2 * 3 * -0.75) / 9);
  h.outputs(0);
  EXPECT_NEAR(h.output(1)[0], 0.0, 1e-15);
}

// Anti-windup by hand. one_link, ref = 0, qd = 0, q = e = +-0.5: tau = M^ (-Lambda^2 e) + g(q) - K sat(s/phi)
// with s = 2 Lambda e + Lambda^2 x, g(0.5) = 4.905 cos 0.5 = 4.30 N m. With Lambda = 1, K = 10, phi = 0.1:
//   x = -10: s ~ -9, sat = -1, tau = -0.275 e + 4.30 + 10 ~ 14 > tau_max = 2: saturated high;
//   x = +10: s ~ +11, sat = +1, tau ~ 4.30 - 10 ~ -5.6 < -2: saturated low.
// The integral enters tau as -K sw(s), s increasing in x: integrating e moves tau towards -e. So at the upper
// limit e < 0 would push further (hold: x' = 0) and e > 0 pulls back (x' = e); at the lower limit the
// reverse.
TEST(Ismc, AntiWindupHoldsOnlyWhenDrivingFurtherIntoTheLimit) {
  TempDir dir;
  for (const bool on : {true, false}) {
    BlockHarness h(one_link(dir, "ismc",
                            std::string("lambda: 1, k: 10, phi: 0.1, tau_max: 2, anti_windup: ") +
                                (on ? "true" : "false")),
                   {1, 0, 0, 1, 1});
    h.set_input(0, {0.0});  // ref
    h.set_input(4, {0.0});  // qd
    for (const double x : {-10.0, 10.0}) {
      for (const double e : {-0.5, 0.5}) {
        h.set_input(3, {e});
        h.x() = {x};
        EXPECT_DOUBLE_EQ(h.outputs(0)[0], x < 0 ? 2.0 : -2.0);
        const bool further = (x < 0 && e < 0) || (x > 0 && e > 0);
        EXPECT_DOUBLE_EQ(h.derivatives(0)[0], on && further ? 0.0 : e)
            << "on=" << on << " x=" << x << " e=" << e;
      }
    }
  }
  // Not saturated (the same state under a limit of 100 N m): the integral integrates e.
  BlockHarness h(one_link(dir, "ismc", "lambda: 1, k: 10, phi: 0.1, tau_max: 100"), {1, 0, 0, 1, 1});
  h.set_input(0, {0.0});
  h.set_input(3, {-0.5});
  h.set_input(4, {0.0});
  h.x() = {-10.0};
  EXPECT_GT(h.outputs(0)[0], 2.0);
  EXPECT_LT(h.output(0)[0], 100.0);
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], -0.5);
}

// Per joint: a two-joint chain where joint 1 sits on its limit and joint 2 does not; only joint 1 holds.
TEST(Ismc, AntiWindupIsPerJoint) {
  TempDir dir;
  const std::string file = dir.write("two_link.yaml", R"(name: two_link
gravity: [0, 0, -9.81]
links:
  - {a: 0.5, alpha: 0, d: 0, mass: 2, com: [-0.25, 0, 0], inertia: [0.05, 0.05, 0.05, 0, 0, 0]}
  - {a: 0.5, alpha: 0, d: 0, mass: 1, com: [-0.25, 0, 0], inertia: [0.02, 0.02, 0.02, 0, 0, 0]}
)");
  BlockHarness h(make_block("ismc", "{model: '" + file + "', lambda: 1, k: [10, 0.1], phi: 0.1, tau_max: 2}"),
                 {2, 0, 0, 2, 2});
  h.set_input(0, {0.0, 0.0});
  h.set_input(3, {-0.01, -0.01});  // e < 0 on both: pushes both torques up
  h.set_input(4, {0.0, 0.0});
  h.x() = {-10.0, -10.0};
  const auto tau = h.outputs(0);
  EXPECT_DOUBLE_EQ(tau[0], 2.0);     // K = 10: saturated high
  EXPECT_LT(std::abs(tau[1]), 2.0);  // K = 0.1: far inside
  EXPECT_EQ(h.derivatives(0), (std::vector<double>{0.0, -0.01}));
}

}  // namespace
}  // namespace blocksim::testing
