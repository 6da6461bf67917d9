// The physical limit (tuning/physical_limit.hpp) against closed forms: a drive strong enough to reach the
// step in one sample, the time-optimal bang-bang trajectory (which the bound must not exceed), and a point
// mass on a vertical axis (q'' = tau / (m l^2)).
#include <gtest/gtest.h>

#include <cmath>

#include "robot/robot.hpp"
#include "tuning/physical_limit.hpp"

namespace blocksim::tuning {
namespace {

TEST(DoubleIntegratorBound, ADriveThatReachesTheStepInOneSampleLeavesOnlyTheFirstSample) {
  // a dt^2 / 2 >= step: q_1 = step is reachable, so only sample 0 (e = step) counts: MSE = step^2 / (N + 1).
  const double dt = 1e-3, step = 0.5, a = 4 * step / (dt * dt);
  const auto b = double_integrator_mse_bound(step, a, 0.1, dt);
  EXPECT_NEAR(b.lower, step * step / 101, 1e-9);
  EXPECT_NEAR(b.primal, step * step / 101, 1e-9);
}

// The sampled MSE of the time-optimal move: full acceleration for T/2, full deceleration for T/2, T = 2
// sqrt(s/a).
double bang_bang_mse(double step, double a, double t_end, double dt) {
  const double t_half = std::sqrt(step / a);
  const int n = static_cast<int>(std::lround(t_end / dt));
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    double q = step;
    if (t <= t_half)
      q = 0.5 * a * t * t;
    else if (t <= 2 * t_half)
      q = step - 0.5 * a * (2 * t_half - t) * (2 * t_half - t);
    sum += (step - q) * (step - q);
  }
  return sum / (n + 1);
}

TEST(DoubleIntegratorBound, LiesBelowTheTimeOptimalMoveAndIsTight) {
  for (double a : {50.0, 400.0, 3000.0}) {
    const double step = 1, t_end = 2, dt = 1e-3;
    const auto b = double_integrator_mse_bound(step, a, t_end, dt);
    const double bb = bang_bang_mse(step, a, t_end, dt);
    EXPECT_LE(b.lower, bb) << "a = " << a;
    EXPECT_LE(b.lower, b.primal);
    // The bound is certified at any iterate; the iterate is good enough that the bound is within 0.1 % of a
    // trajectory the relaxation allows.
    EXPECT_LE(b.primal - b.lower, 1e-3 * b.primal) << "a = " << a << ", " << b.iterations << " iterations";
    // Minimising the squared error rather than the time gains a little, not a lot, over bang-bang (Fuller).
    EXPECT_GT(b.lower, 0.8 * bb) << "a = " << a;
  }
}

TEST(DoubleIntegratorBound, ScalesAsTheSquareRootOfTheInverseAcceleration) {
  // In continuous time J(step, a) = c step^(5/2) / sqrt(a); sampled finely, quadrupling a halves the MSE.
  const auto b1 = double_integrator_mse_bound(1, 100, 4, 1e-3),
             b4 = double_integrator_mse_bound(1, 400, 4, 1e-3);
  EXPECT_NEAR(b4.lower / b1.lower, 0.5, 0.01);
}

TEST(MaxJointAcceleration, PointMassOnAVerticalAxis) {
  // One revolute joint about the vertical z axis (gravity does no work), a point mass m at radius l, no motor
  // or friction: q'' = tau / (m l^2) whatever q and q'.
  robot::RobotModel m;
  m.name = "point_mass";
  m.n = 1;
  auto& link = m.links[0];
  link.a = 0.5;
  link.mass = 2.0;
  robot::finalize(m);
  MotionBox box;
  box.q_lo = robot::VectorJ::Constant(1, -1);
  box.q_hi = robot::VectorJ::Constant(1, 1);
  box.qd_max = robot::VectorJ::Constant(1, 3);
  const double a = max_joint_acceleration(m, 0, box, robot::VectorJ::Constant(1, 10));
  EXPECT_NEAR(a, 10 / (2.0 * 0.25), 1e-9);
}

}  // namespace
}  // namespace blocksim::tuning
