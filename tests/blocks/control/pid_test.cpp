// pid: against the closed-form responses of a first-order plant y' = -a y + b u, the filtered derivative's
// closed form, the clamping anti-windup rule and the gravity feed-forward of a one-link arm.
#include <gtest/gtest.h>

#include <cmath>

#include "scheduler/context.hpp"
#include "tests/blocks/control/control_test_helpers.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/run_helpers.hpp"
#include "util/input_error.hpp"

namespace blocksim::testing {
namespace {

// Input indices of pid: ref, ref_d, q, qd.
constexpr int kRef = 0, kQ = 2;

// The pid (u = tau) in a loop with y' = -a y + b u.
struct FirstOrderLoop : PidFirstOrderLoop {
  FirstOrderLoop(const std::string& params, double a_, double b_)
      : PidFirstOrderLoop("pid", params, {1, 0, 1, 0}, kRef, kQ, a_, b_) {}
};

// P only: y' = -a y + b Kp (r - y) is first order, y(t) = y_ss (1 - exp(-(a + b Kp) t)),
// y_ss = b Kp r / (a + b Kp).
TEST(Pid, ProportionalOnFirstOrderPlantMatchesClosedForm) {
  const double a = 1.5, b = 2.0, kp = 3.0, r = 0.8;
  FirstOrderLoop loop("{kp: 3}", a, b);
  const double p = a + b * kp, yss = b * kp * r / p;
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    loop.step(1e-3, r);
    worst = std::max(worst, std::abs(loop.y - yss * (1 - std::exp(-p * loop.t))));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(loop.y, yss, 1e-5);  // P alone leaves the offset r - y_ss = a r / (a + b Kp)
}

// PI (Kd = 0): with z = int (r - y), y'' + (a + b Kp) y' + b Ki y = b Ki r, y(0) = 0, y'(0) = b Kp r.
// a = 1, b = 2, Kp = 2, Ki = 8: 2 sigma = 5, w^2 = 16, so y = r + exp(-sigma t)(A cos wd t + B sin wd t)
// with sigma = 2.5, wd = sqrt(16 - 6.25), A = -r, B = (b Kp r - sigma r) / wd.
TEST(Pid, ProportionalIntegralOnFirstOrderPlantMatchesSecondOrderClosedForm) {
  const double a = 1, b = 2, kp = 2, ki = 8, r = 1.0;
  FirstOrderLoop loop("{kp: 2, ki: 8}", a, b);
  const double sigma = (a + b * kp) / 2, wd = std::sqrt(b * ki - sigma * sigma);
  const double A = -r, B = (b * kp * r - sigma * r) / wd;
  double worst = 0;
  for (int k = 0; k < 10000; ++k) {
    loop.step(1e-3, r);
    const double t = loop.t;
    worst = std::max(
        worst, std::abs(loop.y - (r + std::exp(-sigma * t) * (A * std::cos(wd * t) + B * std::sin(wd * t)))));
  }
  EXPECT_LT(worst, 1e-9);
  // The integral holds the steady input: u = a r / b, so -Ki x = a r / b.
  EXPECT_NEAR(-ki * loop.pid.x()[0], a * r / b, 1e-6);
}

// The integral state's derivative is e = q - q_d, whatever the gains.
TEST(Pid, IntegralStateDerivativeIsTheError) {
  BlockHarness h(make_block("pid", "{kp: 0, ki: 4}"), {2, 0, 2, 0});
  h.set_input(kRef, {1.0, -2.0});
  h.set_input(kQ, {0.25, 0.5});
  h.x() = {0.3, -0.7, 0, 0};
  const auto& tau = h.outputs(0);
  EXPECT_DOUBLE_EQ(tau[0], -4 * 0.3);
  EXPECT_DOUBLE_EQ(tau[1], -4 * -0.7);
  const auto xdot = h.derivatives(0);
  ASSERT_EQ(xdot.size(), 4u);  // two integrals, two derivative filters
  EXPECT_DOUBLE_EQ(xdot[0], 0.25 - 1.0);
  EXPECT_DOUBLE_EQ(xdot[1], 0.5 + 2.0);
}

// Kd N s/(s + N) of a step e(t) = e0 from a filter state of 0: tau = -Kd N e0 exp(-N t); of a ramp e = c t:
// tau = -Kd c (1 - exp(-N t)).
TEST(Pid, FilteredDerivativeMatchesClosedForm) {
  const double kd = 2, N = 50, e0 = 0.4, c = 1.5;
  for (const bool ramp : {false, true}) {
    BlockHarness h(make_block("pid", "{kp: 0, kd: 2, n_filter: 50}"), {1, 0, 1, 0});
    h.set_input(kRef, {0.0});
    double t = 0, worst = 0;
    const double step = 1e-4;
    auto e_at = [&](double te) { return ramp ? c * te : e0; };
    auto rhs = [&](double te, double xf) {
      h.set_input(kQ, {e_at(te)});
      h.x() = {0.0, xf};
      h.outputs(te);
      return h.derivatives(te)[1];
    };
    double xf = 0;
    for (int k = 0; k < 2000; ++k) {
      const double k1 = rhs(t, xf), k2 = rhs(t + step / 2, xf + step / 2 * k1),
                   k3 = rhs(t + step / 2, xf + step / 2 * k2), k4 = rhs(t + step, xf + step * k3);
      xf += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += step;
      h.set_input(kQ, {e_at(t)});
      h.x() = {0.0, xf};
      const double tau = h.outputs(t)[0];
      const double exact = ramp ? -kd * c * (1 - std::exp(-N * t)) : -kd * N * e0 * std::exp(-N * t);
      worst = std::max(worst, std::abs(tau - exact));
    }
    EXPECT_LT(worst, 1e-8) << (ramp ? "ramp" : "step");
  }
}

// With derivative: measured, de = qd - ref_d and there is no filter state.
TEST(Pid, MeasuredDerivativeUsesVelocities) {
  BlockHarness h(make_block("pid", "{kp: 10, kd: 3, derivative: measured}"), {1, 1, 1, 1});
  EXPECT_EQ(h.block().num_continuous_states(), 1);
  h.set_input(0, {1.0});   // ref
  h.set_input(1, {0.5});   // ref_d
  h.set_input(2, {0.75});  // q
  h.set_input(3, {-1.0});  // qd
  EXPECT_DOUBLE_EQ(h.outputs(0)[0], -(10 * (0.75 - 1.0) + 3 * (-1.0 - 0.5)));
}

TEST(Pid, MeasuredDerivativeNeedsQd) {
  EXPECT_THROW(BlockHarness(make_block("pid", "{kp: 1, derivative: measured}"), {1, 0, 1, 0}), InputError);
  EXPECT_THROW(make_block("pid", "{kp: 1, derivative: both}"), InputError);
}

// Clamping: on the upper limit with e < 0 (the integral term -Ki int e would push tau higher) the integral
// holds; with e > 0 (pulling back) it integrates. Likewise at the lower limit.
TEST(Pid, AntiWindupHoldsOnlyWhenDrivingFurtherIntoTheLimit) {
  BlockHarness h(make_block("pid", "{kp: 0, ki: 1, tau_max: 2}"), {1, 0, 1, 0});
  h.set_input(kRef, {0.0});
  for (const double x : {-10.0, 10.0}) {  // -Ki x = +10: saturated high; = -10: saturated low
    for (const double e : {-0.5, 0.5}) {
      h.set_input(kQ, {e});
      h.x() = {x, 0.0};
      EXPECT_DOUBLE_EQ(h.outputs(0)[0], x < 0 ? 2.0 : -2.0);
      const bool further = (x < 0 && e < 0) || (x > 0 && e > 0);
      EXPECT_DOUBLE_EQ(h.derivatives(0)[0], further ? 0.0 : e) << "x=" << x << " e=" << e;
    }
  }
  // Not saturated: integrates normally.
  h.set_input(kQ, {-0.5});
  h.x() = {-1.0, 0.0};
  EXPECT_DOUBLE_EQ(h.outputs(0)[0], 1.0);
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], -0.5);
}

// anti_windup: false: the same saturated states integrate e whatever the direction.
TEST(Pid, AntiWindupOffAlwaysIntegrates) {
  BlockHarness h(make_block("pid", "{kp: 0, ki: 1, tau_max: 2, anti_windup: false}"), {1, 0, 1, 0});
  h.set_input(kRef, {0.0});
  for (const double x : {-10.0, 10.0}) {
    for (const double e : {-0.5, 0.5}) {
      h.set_input(kQ, {e});
      h.x() = {x, 0.0};
      EXPECT_DOUBLE_EQ(h.outputs(0)[0], x < 0 ? 2.0 : -2.0);
      EXPECT_DOUBLE_EQ(h.derivatives(0)[0], e) << "x=" << x << " e=" << e;
    }
  }
}

// A reference the actuator cannot reach (y' = -y + u needs u = 10 > tau_max = 2): Kp e alone saturates at
// t = 0 and the error never changes sign, so the integral must stay exactly 0 for the whole run. Then a
// reachable reference (needs u = 1.5): the integral is released and removes the error.
TEST(Pid, AntiWindupIntegralStopsGrowingWhileSaturated) {
  FirstOrderLoop loop("{kp: 1, ki: 2, tau_max: 2}", 1.0, 1.0);
  for (int k = 0; k < 5000; ++k) loop.step(1e-3, 10.0);
  EXPECT_EQ(loop.pid.x()[0], 0.0);
  EXPECT_NEAR(loop.y, 2.0 * (1 - std::exp(-5.0)), 1e-9);  // y' = -y + 2 from y = 0
  for (int k = 0; k < 20000; ++k) loop.step(1e-3, 1.5);
  EXPECT_NEAR(loop.y, 1.5, 1e-6);
  EXPECT_NEAR(-2.0 * loop.pid.x()[0] - 1.0 * (loop.y - 1.5), 1.5, 1e-6);  // u = Kp(r - y) - Ki x = 1.5
}

TEST(Pid, TorqueLimitPerJoint) {
  BlockHarness h(make_block("pid", "{kp: [100, 100], tau_max: [1, 3]}"), {2, 0, 2, 0});
  h.set_input(kRef, {1.0, -1.0});
  h.set_input(kQ, {0.0, 0.0});
  const auto& tau = h.outputs(0);
  EXPECT_DOUBLE_EQ(tau[0], 1.0);
  EXPECT_DOUBLE_EQ(tau[1], -3.0);
}

TEST(Pid, GainLengthMustMatchJoints) {
  EXPECT_THROW(BlockHarness(make_block("pid", "{kp: [1, 2]}"), {3, 0, 3, 0}), InputError);
  EXPECT_THROW(BlockHarness(make_block("pid", "{kp: 1, tau_max: [1, 2]}"), {3, 0, 3, 0}), InputError);
  EXPECT_THROW(BlockHarness(make_block("pid", "{kp: 1, n_filter: 0}"), {1, 0, 1, 0}), InputError);
  EXPECT_THROW(BlockHarness(make_block("pid", "{kp: 1}"), {2, 0, 3, 0}), InputError);  // ref 2 wide, q 3
  EXPECT_THROW(make_block("pid", "{kp: -1}"), InputError);
}

// Gravity feed-forward from the one-link arm: at zero error tau = g(q) = 4.905 cos q (by hand, see the
// helpers), so a PD holds the arm with no integral.
TEST(Pid, GravityFeedForwardAddsTheModelsGravityLoad) {
  TempDir dir;
  const std::string file = dir.write("one_link.yaml", kOneLinkYaml);
  BlockHarness h(make_block("pid", "{kp: 5, gravity_model: '" + file + "'}"), {1, 0, 1, 0});
  for (const double q : {0.0, 0.6, 2.0}) {
    h.set_input(kRef, {q});
    h.set_input(kQ, {q});
    EXPECT_NEAR(h.outputs(0)[0], kOneLinkGravity * std::cos(q), 1e-12);
  }
  h.set_input(kRef, {0.1});
  h.set_input(kQ, {0.3});
  EXPECT_NEAR(h.outputs(0)[0], -5 * 0.2 + kOneLinkGravity * std::cos(0.3), 1e-12);
}

TEST(Pid, UnknownGravityModelIsAnInputErrorWithASuggestion) {
  try {
    BlockHarness h(make_block("pid", "{kp: 1, gravity_model: puma56}"), {3, 0, 3, 0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no robot file 'puma56'"), std::string::npos) << e.what();
  }
}

// Run discrete, forward Euler gives the filter xf(k+1) = (1 - T N) xf(k) + T N e(k): stable for T N < 2. The
// compiler refuses T N >= 2 where the diagram is loaded, and a run whose own sample time makes it so.
TEST(Pid, DiscreteFilterThatForwardEulerMakesUnstableIsRefused) {
  TempDir dir;
  const auto diagram = [](const std::string& ts, const std::string& n) {
    return "name: d\nsolver: {method: rk4, t_end: 1.0, dt: 0.01}\nparameters: {Ts: " + ts +
           "}\nblocks:\n"
           "  - {name: ref, type: constant, params: {value: 1.0}}\n"
           "  - {name: ctrl, type: pid, sample_time: $Ts, params: {kp: 2, kd: 0.1, n_filter: " +
           n +
           "}}\n"
           "  - {name: plant, type: integrator}\n"
           "connections: [ref -> ctrl.ref, plant -> ctrl.q, ctrl -> plant]\n";
  };
  // T N = 0.05 * 100 = 5.
  const std::string e = dir.relative(error_text([&] { load_text(dir, diagram("0.05", "100")); }));
  EXPECT_NE(e.find("error: block 'ctrl', parameter 'n_filter': is 100 with sample_time 0.05: T N = 5 >= 2"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("use n_filter < 2/T = 40"), std::string::npos) << e;
  // T N = 0.05 * 39 = 1.95 is stable; a run at Ts = 0.1 makes it 3.9.
  auto d = load_text(dir, diagram("0.05", "39"), {}, "ok.yaml");
  EXPECT_NO_THROW({ Context ctx(d); });
  EXPECT_THROW({ Context ctx(d, ParameterSet::from_set_args({"Ts=0.1"})); }, InputError);
}

}  // namespace
}  // namespace blocksim::testing
