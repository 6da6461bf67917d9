// pid_controller: against closed-form responses of a first-order plant y' = -a y + g u, the setpoint weights'
// kicks, the ideal form's equivalence to the parallel one, the discrete methods' difference equations written
// from their transfer functions, both anti-windup laws in saturated loops, and the refused periods.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "tests/blocks/control/control_test_helpers.hpp"
#include "tests/support/block_harness.hpp"
#include "util/input_error.hpp"

namespace blocksim::testing {
namespace {

constexpr int kSetpoint = 0, kMeasurement = 1;

// The controller in a loop with y' = -a y + g u; its states are x = [xi, xf].
struct FirstOrderLoop : PidFirstOrderLoop {
  FirstOrderLoop(const std::string& params, double a_, double g_)
      : PidFirstOrderLoop("pid_controller", params, {1, 1}, kSetpoint, kMeasurement, a_, g_) {}
};

// P only: y' = -a y + g P (r - y): y(t) = y_ss (1 - exp(-(a + g P) t)), y_ss = g P r / (a + g P).
TEST(PidController, ProportionalOnFirstOrderPlantMatchesClosedForm) {
  const double a = 1.5, g = 2.0, P = 3.0, r = 0.8;
  FirstOrderLoop loop("{p: 3}", a, g);
  const double s = a + g * P, yss = g * P * r / s;
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    loop.step(1e-3, r);
    worst = std::max(worst, std::abs(loop.y - yss * (1 - std::exp(-s * loop.t))));
  }
  EXPECT_LT(worst, 1e-9);
}

// PI: with xi' = I (r - y), y'' + (a + g P) y' + g I y = g I r, y(0) = 0, y'(0) = g P r. a = 1, g = 2, P = 2,
// I = 8: sigma = 2.5, wd = sqrt(16 - 6.25), y = r + exp(-sigma t)(A cos wd t + B sin wd t), A = -r,
// B = (g P r - sigma r) / wd.
TEST(PidController, ProportionalIntegralOnFirstOrderPlantMatchesSecondOrderClosedForm) {
  const double a = 1, g = 2, P = 2, I = 8, r = 1.0;
  FirstOrderLoop loop("{p: 2, i: 8}", a, g);
  const double sigma = (a + g * P) / 2, wd = std::sqrt(g * I - sigma * sigma);
  const double A = -r, B = (g * P * r - sigma * r) / wd;
  double worst = 0;
  for (int k = 0; k < 10000; ++k) {
    loop.step(1e-3, r);
    const double t = loop.t;
    worst = std::max(
        worst, std::abs(loop.y - (r + std::exp(-sigma * t) * (A * std::cos(wd * t) + B * std::sin(wd * t)))));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(loop.pid.x()[0], a * r / g, 1e-6);  // the integral term holds the steady input u = a r / g
}

// PID with the filter and setpoint weights, state s = [y, xi, xf], a linear system s' = M s + q r:
//   u = P (b r - y) + xi + N (D (c r - y) - xf),  y' = -a y + g u,  xi' = I (r - y),  xf' = N (D (c r - y) -
//   xf)
// Its closed form s(t) = s_ss + V exp(L t) V^-1 (s(0) - s_ss), s_ss = -M^-1 q r, from M's eigenvectors.
TEST(PidController, FilteredPidOnFirstOrderPlantMatchesClosedForm) {
  const double a = 1, g = 2, P = 1.5, I = 3, D = 0.2, N = 20, b = 0.7, c = 0.4, r = 1.0;
  FirstOrderLoop loop("{p: 1.5, i: 3, d: 0.2, n: 20, b: 0.7, c: 0.4}", a, g);
  Eigen::Matrix3d M;
  M << -a - g * (P + N * D), g, -g * N,  //
      -I, 0, 0,                          //
      -N * D, 0, -N;
  const Eigen::Vector3d q(g * (P * b + N * D * c), I, N * D * c);
  const Eigen::Vector3d ss = -M.inverse() * q * r;
  Eigen::EigenSolver<Eigen::Matrix3d> es(M);
  const Eigen::Matrix3cd V = es.eigenvectors();
  const Eigen::Vector3cd w0 = V.inverse() * (Eigen::Vector3d::Zero() - ss).cast<std::complex<double>>();
  double worst = 0, worst_u = 0;
  for (int k = 0; k < 5000; ++k) {
    loop.step(2e-4, r);
    Eigen::Vector3cd e;
    for (int j = 0; j < 3; ++j) e(j) = std::exp(es.eigenvalues()(j) * loop.t) * w0(j);
    const Eigen::Vector3d s = ss + (V * e).real();
    worst = std::max(worst, std::abs(loop.y - s(0)));
    const double u = P * (b * r - s(0)) + s(1) + N * (D * (c * r - s(0)) - s(2));
    worst_u = std::max(worst_u, std::abs(loop.u - u));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_u, 1e-8);
  EXPECT_NEAR(ss(0), r, 1e-12);  // integral action: the loop settles with no offset
}

// At a setpoint step from rest (y = 0, states 0): c = 0 puts the derivative on the measurement alone, so
// u(0+) = P b r exactly; c = 1 adds the filter's kick D N r.
TEST(PidController, SetpointWeightCDecidesTheDerivativeKick) {
  const double P = 2, b = 0.5, D = 0.3, N = 40, r = 1.25;
  BlockHarness no_kick(make_block("pid_controller", "{p: 2, d: 0.3, n: 40, b: 0.5, c: 0}"), {1, 1});
  no_kick.set_input(kSetpoint, {r});
  EXPECT_EQ(no_kick.outputs(0)[0], P * b * r);
  BlockHarness kick(make_block("pid_controller", "{p: 2, d: 0.3, n: 40, b: 0.5, c: 1}"), {1, 1});
  kick.set_input(kSetpoint, {r});
  EXPECT_DOUBLE_EQ(kick.outputs(0)[0], P * b * r + D * N * r);
}

// Ideal P [e_b + I int e + D ...] with (P, I, D) is the parallel form with (P, P I, P D): the same loop gives
// the same u at every step.
TEST(PidController, IdealFormEqualsParallelWithScaledGains) {
  const double P = 2.5, I = 1.2, D = 0.08;
  const std::string common = "n: 30, b: 0.8, c: 0.5, ";
  FirstOrderLoop ideal("{form: ideal, " + common + "p: 2.5, i: 1.2, d: 0.08}", 1.0, 1.5);
  FirstOrderLoop parallel("{" + common + "p: " + std::to_string(P) + ", i: " + std::to_string(P * I) +
                              ", d: " + std::to_string(P * D) + "}",
                          1.0, 1.5);
  double worst = 0, biggest = 0;
  for (int k = 0; k < 3000; ++k) {
    ideal.step(1e-3, 1.0);
    parallel.step(1e-3, 1.0);
    worst = std::max(worst, std::abs(ideal.u - parallel.u));
    biggest = std::max(biggest, std::abs(parallel.u));
  }
  EXPECT_GT(biggest, 1.0);
  EXPECT_LT(worst, 1e-12 * biggest);
}

// The discrete forms, open loop over 12 hits of varying r[k], y[k], against the recurrences of Simulink's
// transfer functions written out by hand (at rest before k = 0: w[-1] = v[-1] = fd[-1] = 0, xi[-1] = x0_i):
//   integral I alpha(z) e:  FE xi[k] = xi[k-1] + T w[k-1];  BE xi[k] = xi[k-1] + T w[k];
//                           trapezoidal xi[k] = xi[k-1] + T/2 (w[k] + w[k-1]);  w = I e
//   derivative D N / (1 + N alpha(z)) v, from (1 + N alpha) fd = D N v:
//     FE ((z-1) + N T) fd = D N (z-1) v:          fd[k] = (1 - N T) fd[k-1] + D N (v[k] - v[k-1])
//     BE ((z-1) + N T z) fd = D N (z-1) v:         fd[k] = (fd[k-1] + D N (v[k] - v[k-1])) / (1 + N T)
//     trapezoidal ((z-1) + N T/2 (z+1)) fd = ...:  fd[k] = ((1 - N T/2) fd[k-1] + D N dv) / (1 + N T/2)
//   u[k] = P (b r - y) + xi[k] + fd[k]
TEST(PidController, DiscreteMethodsFollowTheirDifferenceEquations) {
  const double T = 0.01, P = 1.7, I = 4.0, D = 0.05, N = 60, b = 0.9, c = 0.6, x0i = 0.25;
  const char* methods[] = {"forward_euler", "backward_euler", "trapezoidal"};
  for (int mi = 0; mi < 3; ++mi) {
    for (int mf = 0; mf < 3; ++mf) {
      SCOPED_TRACE(std::string("integrator ") + methods[mi] + ", filter " + methods[mf]);
      BlockHarness h(
          make_block("pid_controller", std::string("{p: 1.7, i: 4, d: 0.05, n: 60, b: 0.9, c: 0.6, "
                                                   "x0_i: 0.25, integrator_method: ") +
                                           methods[mi] + ", filter_method: " + methods[mf] + "}"),
          {1, 1}, T);
      double xi = x0i, w_prev = 0, fd = 0, v_prev = 0;
      for (int k = 0; k < 15; ++k) {
        const double r = 1.0 + 0.5 * std::sin(0.7 * k), y = 0.3 * k - 0.02 * k * k;
        const double w = I * (r - y), v = c * r - y;
        if (mi == 0) xi = k == 0 ? x0i : xi + T * w_prev;
        if (mi == 1) xi += T * w;
        if (mi == 2) xi += T / 2 * (w + w_prev);
        const double dv = D * N * (v - v_prev);
        if (mf == 0) fd = (1 - N * T) * fd + dv;
        if (mf == 1) fd = (fd + dv) / (1 + N * T);
        if (mf == 2) fd = ((1 - N * T / 2) * fd + dv) / (1 + N * T / 2);
        w_prev = w, v_prev = v;
        h.set_input(kSetpoint, {r});
        h.set_input(kMeasurement, {y});
        const double want = P * (b * r - y) + xi + fd;
        EXPECT_NEAR(h.hit(k * T)[0], want, 1e-12 * std::max(1.0, std::abs(want))) << "k = " << k;
      }
      EXPECT_EQ(h.block().num_discrete_states(), 2);
      for (double xdot : h.derivatives(0.15)) EXPECT_EQ(xdot, 0.0);  // the continuous states stay put
    }
  }
}

// Output held between hits is the engine's; the block computes the same u for the same inputs and z.
TEST(PidController, DiscreteOutputReadsOnlyInputsAndState) {
  BlockHarness h(make_block("pid_controller", "{p: 1, i: 2, integrator_method: backward_euler}"), {1, 1},
                 0.1);
  h.set_input(kSetpoint, {1.0});
  EXPECT_DOUBLE_EQ(h.outputs(0)[0], 1.0 + 0.1 * 2);
  EXPECT_DOUBLE_EQ(h.outputs(0)[0], 1.0 + 0.1 * 2);
  h.update(0);
  EXPECT_DOUBLE_EQ(h.z()[0], 0.2);
}

// Clamping, continuous: on the upper limit the integrator holds while I e > 0 (pushing further up) and
// integrates when I e < 0; likewise at the lower limit; inside the limits it integrates. With a negative P in
// the ideal form the push reverses.
TEST(PidController, ClampingHoldsOnlyWhenPushingFurtherOut) {
  BlockHarness h(make_block("pid_controller", "{p: 0, i: 1, u_min: -2, u_max: 2, anti_windup: clamping}"),
                 {1, 1});
  for (const double xi : {10.0, -10.0}) {
    for (const double e : {0.5, -0.5}) {
      h.set_input(kSetpoint, {e});
      h.set_input(kMeasurement, {0.0});
      h.x() = {xi, 0.0};
      EXPECT_EQ(h.outputs(0)[0], xi > 0 ? 2.0 : -2.0);
      const bool further = (xi > 0) == (e > 0);
      EXPECT_EQ(h.derivatives(0)[0], further ? 0.0 : e) << "xi=" << xi << " e=" << e;
    }
  }
  h.x() = {1.0, 0.0};
  EXPECT_EQ(h.outputs(0)[0], 1.0);
  EXPECT_EQ(h.derivatives(0)[0], -0.5);

  BlockHarness ideal(
      make_block("pid_controller", "{form: ideal, p: -1, i: 1, u_min: -2, u_max: 2, anti_windup: clamping}"),
      {1, 1});
  ideal.set_input(kSetpoint, {0.5});
  ideal.x() = {-10.0, 0.0};  // u_unsat = -1 (0.5 - 10) = 9.5: high; I e = 0.5 moves u by -0.5: inward
  EXPECT_EQ(ideal.outputs(0)[0], 2.0);
  EXPECT_EQ(ideal.derivatives(0)[0], 0.5);
}

// A setpoint the actuator cannot reach (y' = -y + u needs u = 10 > u_max = 2): clamping keeps the integral at
// exactly x0_i for the whole run and y follows y' = -y + 2. Back-calculation instead settles where its
// input is 0: I e + kb (u_max - u_unsat) = 0 with y = u_max, e = r - u_max, u_unsat = P e + xi, so
// xi = u_max - P e + I e / kb.
TEST(PidController, AntiWindupLawsInASaturatedLoop) {
  const double r = 10, umax = 2, P = 1, I = 2, kb = 4;
  FirstOrderLoop clamp("{p: 1, i: 2, u_max: 2, anti_windup: clamping, x0_i: 0.5}", 1.0, 1.0);
  for (int k = 0; k < 5000; ++k) clamp.step(1e-3, r);
  EXPECT_EQ(clamp.pid.x()[0], 0.5);
  EXPECT_NEAR(clamp.y, umax * (1 - std::exp(-5.0)), 1e-9);

  FirstOrderLoop back("{p: 1, i: 2, u_max: 2, anti_windup: back_calculation, kb: 4}", 1.0, 1.0);
  for (int k = 0; k < 20000; ++k) back.step(1e-3, r);
  const double e = r - umax;
  EXPECT_NEAR(back.y, umax, 1e-6);
  EXPECT_NEAR(back.pid.x()[0], umax - P * e + I * e / kb, 1e-6);
  // The law itself at one point: xi' = I e + kb (u - u_unsat).
  back.pid.set_input(kSetpoint, {r});
  back.pid.set_input(kMeasurement, {0.0});
  back.pid.x() = {3.0, 0.0};
  EXPECT_EQ(back.pid.outputs(0)[0], umax);
  EXPECT_DOUBLE_EQ(back.pid.derivatives(0)[0], I * r + kb * (umax - (P * r + 3.0)));

  FirstOrderLoop none("{p: 1, i: 2, u_max: 2}", 1.0, 1.0);  // no anti-windup: the integral winds up
  for (int k = 0; k < 1000; ++k) none.step(1e-3, r);
  EXPECT_GT(none.pid.x()[0], 10.0);
}

// Discrete, hand-stepped: a sampled PI (forward Euler) on y[k+1] = 0.9 y[k] + 0.1 u[k] with u_max = 1 and a
// setpoint it cannot reach. Clamping: si stays x0_i = 0 while u_unsat = P e + si > 1 and I e > 0.
// Back-calculation: si[k+1] = si[k] + T (I e[k] + kb (u[k] - u_unsat[k])).
TEST(PidController, DiscreteAntiWindupHandStepped) {
  const double T = 0.1, P = 0.5, I = 3, kb = 2, umax = 1, r = 5;
  for (const char* law : {"clamping", "back_calculation"}) {
    SCOPED_TRACE(law);
    const bool clamping = std::string(law) == "clamping";
    BlockHarness h(make_block("pid_controller",
                              std::string("{p: 0.5, i: 3, kb: 2, u_max: 1, anti_windup: ") + law + "}"),
                   {1, 1}, T);
    double y = 0, si = 0;
    for (int k = 0; k < 30; ++k) {
      const double e = r - y, u_unsat = P * e + si, u = std::min(u_unsat, umax);
      h.set_input(kSetpoint, {r});
      h.set_input(kMeasurement, {y});
      EXPECT_DOUBLE_EQ(h.hit(k * T)[0], u) << "k = " << k;
      EXPECT_DOUBLE_EQ(h.z()[0], clamping ? 0.0 : si + T * (I * e + kb * (u - u_unsat))) << "k = " << k;
      if (!clamping) si += T * (I * e + kb * (u - u_unsat));
      y = 0.9 * y + 0.1 * u;
    }
    EXPECT_GT(y, 0.9 * umax);  // saturated all along: y approaches u_max
  }
}

// Widths: per-element gains, both inputs the same width.
TEST(PidController, PerElementGainsAndLimits) {
  BlockHarness h(make_block("pid_controller", "{p: [1, 3], u_max: [10, 2]}"), {2, 2});
  h.set_input(kSetpoint, {1.0, 1.0});
  h.set_input(kMeasurement, {0.5, 0.0});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0.5, 2.0}));
  // The width is the widest input's, or the per-element parameters' when they are lists.
  EXPECT_TRUE(refused_with("pid_controller", "{p: 1}", {2, 3}, "input 'setpoint' has width 2"));
  EXPECT_TRUE(refused_with("pid_controller", "{p: [1, 2]}", {3, 3}, "input 'setpoint' has width 3"));
  EXPECT_TRUE(refused_with("pid_controller", "{p: [1, 2], i: [1, 2, 3]}", {3, 3}, "parameter 'i'"));
}

// The corners are zero-crossing surfaces; a solver that locates them holds the piece inside a step.
TEST(PidController, LimitsAreZeroCrossings) {
  BlockHarness h(make_block("pid_controller", "{p: 2, u_min: -1, u_max: 3}"), {1, 1});
  h.set_input(kSetpoint, {1.0});
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{2.0 + 1, 2.0 - 3}));
  h.set_locates_events(true);
  h.set_input(kSetpoint, {2.0});
  EXPECT_EQ(h.outputs(0)[0], 3.0);  // major step: enters the upper limit
  h.set_input(kSetpoint, {1.0});
  EXPECT_EQ(h.outputs(0, -1, /*major=*/false)[0], 3.0);  // held until the engine locates the crossing
  EXPECT_EQ(h.outputs(0)[0], 2.0);
  BlockHarness unlimited(make_block("pid_controller", "{p: 2}"), {1, 1});
  EXPECT_EQ(unlimited.block().num_zero_crossings(), 0);
}

TEST(PidController, RefusesAnUnstableForwardEulerFilter) {
  // T N = 0.05 * 40 = 2: the pole 1 - N T = -1.
  try {
    BlockHarness h(make_block("pid_controller", "{p: 1, d: 0.1, n: 40}"), {1, 1}, 0.05);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("parameter 'n'"), std::string::npos) << what;
    EXPECT_NE(what.find("N T = 2 >= 2"), std::string::npos) << what;
    EXPECT_NE(what.find("take n < 2/T = 40"), std::string::npos) << what;
    EXPECT_NE(what.find("backward_euler or trapezoidal"), std::string::npos) << what;
    EXPECT_EQ(e.loc().line, 1);  // at n's value in "{p: 1, d: 0.1, n: 40}"
    EXPECT_EQ(e.loc().col, 19);
  }
  // Stable: below 2/T, the other filter methods, or no derivative branch at all.
  EXPECT_NO_THROW(BlockHarness(make_block("pid_controller", "{p: 1, d: 0.1, n: 39}"), {1, 1}, 0.05));
  EXPECT_NO_THROW(BlockHarness(make_block("pid_controller", "{d: 0.1, n: 40, filter_method: backward_euler}"),
                               {1, 1}, 0.05));
  EXPECT_NO_THROW(BlockHarness(make_block("pid_controller", "{d: 0.1, n: 400, filter_method: trapezoidal}"),
                               {1, 1}, 0.05));
  EXPECT_NO_THROW(BlockHarness(make_block("pid_controller", "{p: 1, i: 2, n: 400}"), {1, 1}, 0.05));
  EXPECT_NO_THROW(
      BlockHarness(make_block("pid_controller", "{p: 1, d: 0.1, n: 400}"), {1, 1}));  // continuous
  // Back-calculation's tracking loop while saturated: T kb = 0.05 * 40 = 2.
  try {
    BlockHarness h(make_block("pid_controller", "{i: 1, u_max: 1, anti_windup: back_calculation, kb: 40}"),
                   {1, 1}, 0.05);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'kb'"), std::string::npos) << e.what();
  }
}

TEST(PidController, RefusesBadChoicesAndLimits) {
  expect_input_errors("pid_controller",
                      {"{form: series}", "{integrator_method: euler}", "{filter_method: rk4}",
                       "{anti_windup: clamp}", "{n: -1}", "{kb: -1}"});
  EXPECT_TRUE(refused_with("pid_controller", "{u_min: 2, u_max: 1}", {1, 1}, "'u_min': is above u_max"));
  EXPECT_TRUE(refused_with("pid_controller", "{n: 0}", {1, 1}, "'n': must be > 0"));
  try {
    make_block("pid_controller", "{anti_windup: clampng}");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.formatted().find("did you mean 'clamping'?"), std::string::npos) << e.formatted();
  }
}

}  // namespace
}  // namespace blocksim::testing
