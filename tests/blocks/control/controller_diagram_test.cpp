// The controllers inside real diagrams run by the engine: port names, width inference, unconnected optional
// inputs, robot files found by name next to the diagram, and discrete operation (sample_time) where the
// engine advances the controller's states by forward Euler at its hits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/blocks/control/control_test_helpers.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim::testing {
namespace {

// Discrete PI at T = 10 ms on y' = -y + 2u (rk4, 1 ms). At hit k: u_k = -(Kp (y_k - r) + Ki x_k), then
// x_{k+1} = x_k + T (y_k - r); the plant sees u_k held over the period, so exactly
// y_{k+1} = exp(-T) y_k + 2 (1 - exp(-T)) u_k.
TEST(ControllerDiagram, DiscretePidFollowsTheSampledRecursion) {
  TempDir dir;
  auto d = load_text(dir, R"(name: pid_discrete
solver: {method: rk4, t_end: 5.0, dt: 0.001, log_dt: 0.01}
blocks:
  - {name: ref,   type: constant, params: {value: 1.0}}
  - {name: ctrl,  type: pid, sample_time: 0.01, params: {kp: 2, ki: 8}}
  - {name: plant, type: transfer_fcn, params: {num: [2], den: [1, 1]}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y, u]}}
connections:
  - ref -> ctrl.ref
  - plant -> ctrl.q
  - ctrl -> plant
  - plant -> scope.u1
  - ctrl -> scope.u2
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto y = column(ctx, "scope", "y"), u = column(ctx, "scope", "u");
  ASSERT_EQ(y.size(), 501u);
  const double T = 0.01, kp = 2, ki = 8, r = 1;
  double yk = 0, xk = 0, worst = 0;
  for (size_t k = 0; k < y.size(); ++k) {
    const double uk = -(kp * (yk - r) + ki * xk);
    worst = std::max({worst, std::abs(y[k] - yk), std::abs(u[k] - uk)});
    xk += T * (yk - r);
    yk = std::exp(-T) * yk + 2 * (1 - std::exp(-T)) * uk;
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(y.back(), r, 1e-3);  // integral action
}

// One link turning about the vertical, as robots/flat_link.yaml next to the diagram (found by name).
void write_flat_link(const TempDir& dir) {
  dir.write("robots/flat_link.yaml", R"(name: flat_link
gravity: [0, 0, -9.81]
links:
  - {a: 0.5, alpha: 0, d: 0, mass: 2, com: [-0.25, 0, 0], inertia: [0.05, 0.05, 0.05, 0, 0, 0], Jm: 1.0e-3, G: 10}
)");
}

// A link turning about the vertical (no gravity torque) without friction: M q'' = tau with M = 0.275, built
// from a gain and two integrators. computed_torque finds its robot file by name in robots/ next to the
// diagram; with the exact model e = -(1 + w t) exp(-w t) for Kp = w^2, Kd = 2 w (w = 4).
TEST(ControllerDiagram, ComputedTorqueOnDoubleIntegratorMatchesClosedForm) {
  TempDir dir;
  write_flat_link(dir);
  auto d = load_text(dir, R"(name: ct_link
solver: {method: rk4, t_end: 2.0, dt: 0.001, log_dt: 0.01}
blocks:
  - {name: ref,   type: constant, params: {value: 1.0}}
  - {name: ctrl,  type: computed_torque, params: {model: flat_link, kp: 16, kd: 8}}
  - {name: acc,   type: gain, params: {k: "1/0.275"}}
  - {name: vel,   type: integrator}
  - {name: pos,   type: integrator}
  - {name: scope, type: scope, params: {file: q.csv, labels: [q]}}
connections:
  - ref -> ctrl.ref
  - pos -> ctrl.q
  - vel -> ctrl.qd
  - ctrl -> acc
  - acc -> vel
  - vel -> pos
  - pos -> scope
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = column(ctx, "scope", "t"), q = column(ctx, "scope", "q");
  double worst = 0;
  for (size_t k = 1; k < t.size(); ++k) {
    worst = std::max(worst, std::abs((q[k] - 1.0) + (1 + 4 * t[k]) * std::exp(-4 * t[k])));
  }
  EXPECT_LT(worst, 1e-8);
}

// smc and ismc run discrete at 1 ms on the same link (exact model, phi > 0): both settle on the reference,
// and the sliding output s can be scoped.
TEST(ControllerDiagram, DiscreteSlidingModeSettles) {
  for (const char* type : {"smc", "ismc"}) {
    TempDir dir;
    write_flat_link(dir);
    auto d = load_text(
        dir,
        std::string(R"(name: sm_link
solver: {method: rk4, t_end: 3.0, dt: 0.001, log_dt: 0.01}
blocks:
  - {name: ref,   type: constant, params: {value: 1.0}}
  - {name: ctrl,  type: )") +
            type +
            R"(, sample_time: 0.001, params: {model: flat_link, lambda: 4, k: 5, phi: 0.05, output_s: true}}
  - {name: acc,   type: gain, params: {k: "1/0.275"}}
  - {name: vel,   type: integrator}
  - {name: pos,   type: integrator}
  - {name: scope, type: scope, params: {file: q.csv, labels: [q, s]}}
connections:
  - ref -> ctrl.ref
  - pos -> ctrl.q
  - vel -> ctrl.qd
  - ctrl.tau -> acc
  - acc -> vel
  - vel -> pos
  - pos -> scope.u1
  - ctrl.s -> scope.u2
)");
    Context ctx(d);
    ASSERT_TRUE(simulate(ctx, d->solver()).ok) << type;
    const auto q = column(ctx, "scope", "q"), s = column(ctx, "scope", "s");
    EXPECT_DOUBLE_EQ(s.front(), std::string(type) == "smc" ? -4.0 : -8.0) << type;  // L e(0) or 2 L e(0)
    EXPECT_NEAR(q.back(), 1.0, 1e-3) << type;
    EXPECT_LT(std::abs(s.back()), 1e-3) << type;
  }
}

// A real drive: the link's file limits it to 1 N m and the ismc knows that limit (tau_max: 1). A 1 rad step
// from an integral at 0 saturates the torque for most of the move (1 N m / 0.275 kg m^2 = 3.6 rad/s^2).
// Without anti-windup the integral winds up over the whole saturated phase and unwinds through an overshoot;
// with it, the integral is held while saturated and the step overshoots less. Both settle.
TEST(ControllerDiagram, SaturatedIsmcStepOvershootsLessWithAntiWindup) {
  double peak[2] = {0, 0}, tail_error[2] = {0, 0};  // [0]: with anti-windup; tail: max |q - 1| for t >= 6 s
  for (const bool aw : {true, false}) {
    TempDir dir;
    dir.write("robots/flat_link.yaml", R"(name: flat_link
gravity: [0, 0, -9.81]
links:
  - {a: 0.5, alpha: 0, d: 0, mass: 2, com: [-0.25, 0, 0], inertia: [0.05, 0.05, 0.05, 0, 0, 0], Jm: 1.0e-3, G: 10,
     tau_max: 1}
)");
    auto d = load_text(dir, std::string(R"(name: ismc_saturated
solver: {method: rk4, t_end: 8.0, dt: 0.001, log_dt: 0.01}
blocks:
  - {name: ref,   type: constant, params: {value: 1.0}}
  - {name: ctrl,  type: ismc, params: {model: flat_link, lambda: 4, k: 5, phi: 0.05, tau_max: 1, anti_windup: )") +
                                (aw ? "true" : "false") + R"(}}
  - {name: arm,   type: robot_dynamics, params: {model: flat_link}}
  - {name: scope, type: scope, params: {file: q.csv, labels: [q, tau]}}
  - {name: enc,   type: terminator}
connections:
  - ref -> ctrl.ref
  - arm.q -> ctrl.q
  - arm.qd -> ctrl.qd
  - ctrl -> arm.tau
  - arm.q -> scope.u1
  - arm.tau_applied -> scope.u2
  - arm.q_enc -> enc
)");
    Context ctx(d);
    ASSERT_TRUE(simulate(ctx, d->solver()).ok);
    const auto t = column(ctx, "scope", "t"), q = column(ctx, "scope", "q"),
               tau = column(ctx, "scope", "tau");
    EXPECT_DOUBLE_EQ(tau[0], 1.0);  // saturated from the start
    peak[aw ? 0 : 1] = *std::max_element(q.begin(), q.end());
    for (size_t k = 0; k < q.size(); ++k) {
      if (t[k] >= 6.0) tail_error[aw ? 0 : 1] = std::max(tail_error[aw ? 0 : 1], std::abs(q[k] - 1.0));
    }
  }
  EXPECT_LT(peak[0], peak[1] - 0.05) << "with " << peak[0] << ", without " << peak[1];
  EXPECT_GT(peak[1], 1.05);        // the wound-up integral really overshoots
  EXPECT_LT(tail_error[0], 1e-3);  // with anti-windup: settled
  EXPECT_GT(tail_error[1], 0.1);   // without: still swinging
}

}  // namespace
}  // namespace blocksim::testing
