#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// The rest-to-rest quintic by hand: q = q0 + d (10 u^3 - 15 u^4 + 6 u^5), u = (t - t0) / T, and its
// derivatives in t.
struct Expected {
  double q, qd, qdd;
};
Expected rest_to_rest(double q0, double qf, double t0, double T, double t) {
  const double u = (t - t0) / T, d = qf - q0;
  return {q0 + d * (10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5)),
          d * (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)) / T,
          d * (60 * u - 180 * u * u + 120 * std::pow(u, 3)) / (T * T)};
}

TEST(JtrajBlock, FollowsTheClosedFormQuinticAtRandomTimes) {
  BlockHarness h(make_block("jtraj", "{q0: [0.5, -1], qf: [2, 0.25], duration: 1.5, t_start: 0.5}"), {});
  ASSERT_EQ(h.output_width(0), 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> when(0.5, 2.0);
  const double q0[] = {0.5, -1}, qf[] = {2, 0.25};
  for (int k = 0; k < 50; ++k) {
    const double t = when(rng);
    h.outputs(t);
    for (int j = 0; j < 2; ++j) {
      const Expected e = rest_to_rest(q0[j], qf[j], 0.5, 1.5, t);
      EXPECT_NEAR(h.output(0)[static_cast<size_t>(j)], e.q, 1e-12) << "t = " << t;
      EXPECT_NEAR(h.output(1)[static_cast<size_t>(j)], e.qd, 1e-12) << "t = " << t;
      EXPECT_NEAR(h.output(2)[static_cast<size_t>(j)], e.qdd, 1e-12) << "t = " << t;
    }
  }
}

TEST(JtrajBlock, RestsAtTheEndsOutsideTheMotion) {
  BlockHarness h(make_block("jtraj", "{q0: 1, qf: 3, duration: 2, t_start: 1}"), {});
  EXPECT_EQ(h.output_width(0), 1);
  for (double t : {0.0, 0.5, 1.0}) {
    h.outputs(t);
    EXPECT_EQ(h.output(0)[0], 1);
    EXPECT_EQ(h.output(1)[0], 0);
    EXPECT_EQ(h.output(2)[0], 0);
  }
  h.outputs(2.0);  // halfway: the quintic is symmetric, at its peak speed 15/8 d/T and zero acceleration
  EXPECT_NEAR(h.output(0)[0], 2, 1e-15);
  EXPECT_NEAR(h.output(1)[0], 15.0 / 8 * 2 / 2, 1e-15);
  EXPECT_NEAR(h.output(2)[0], 0, 1e-15);
  for (double t : {3.0, 10.0}) {
    h.outputs(t);
    EXPECT_EQ(h.output(0)[0], 3);
    EXPECT_EQ(h.output(1)[0], 0);
    EXPECT_EQ(h.output(2)[0], 0);
  }
}

// With end velocities the quintic is the one with q(0) = q0, q'(0) = qd0, q(T) = qf, q'(T) = qdf and zero
// acceleration at both ends: six conditions fix its six coefficients.
TEST(JtrajBlock, EndVelocitiesAreMetWithZeroEndAccelerations) {
  BlockHarness h(make_block("jtraj", "{q0: [0, 1], qf: [1, -1], duration: 2, qd0: [0.5, -0.2], qdf: 0.3}"),
                 {});
  const double q0[] = {0, 1}, qf[] = {1, -1}, qd0[] = {0.5, -0.2}, qdf[] = {0.3, 0.3};
  const double eps = 1e-12;  // just inside the motion
  h.outputs(eps);
  for (size_t j = 0; j < 2; ++j) {
    EXPECT_NEAR(h.output(0)[j], q0[j], 1e-11);
    EXPECT_NEAR(h.output(1)[j], qd0[j], 1e-11);
    EXPECT_NEAR(h.output(2)[j], 0, 1e-10);  // it grows as 6 a3 eps / T^3 from the end
  }
  h.outputs(2 - eps);
  for (size_t j = 0; j < 2; ++j) {
    EXPECT_NEAR(h.output(0)[j], qf[j], 1e-11);
    EXPECT_NEAR(h.output(1)[j], qdf[j], 1e-11);
    EXPECT_NEAR(h.output(2)[j], 0, 1e-10);  // it grows as 6 a3 eps / T^3 from the end
  }
}

// Velocity and acceleration are the derivatives of position: central differences at 1e-5 agree to 1e-8.
TEST(JtrajBlock, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  BlockHarness h(make_block("jtraj", "{q0: 0, qf: 2, duration: 3, qd0: 1, qdf: -0.5}"), {});
  const double dt = 1e-5;
  for (double t : {0.3, 1.1, 2.0, 2.9}) {
    const double qm = h.outputs(t - dt)[0], vm = h.output(1)[0];
    const double qp = h.outputs(t + dt)[0], vp = h.output(1)[0];
    h.outputs(t);
    EXPECT_NEAR(h.output(1)[0], (qp - qm) / (2 * dt), 1e-8);
    EXPECT_NEAR(h.output(2)[0], (vp - vm) / (2 * dt), 1e-7);
  }
}

TEST(JtrajBlock, StartAndEndAreBreakpoints) {
  BlockHarness h(make_block("jtraj", "{q0: 0, qf: 1, duration: 2, t_start: 1}"), {});
  EXPECT_EQ(h.breakpoints(10), (std::vector<double>{1, 3}));
  EXPECT_EQ(h.breakpoints(2), (std::vector<double>{1}));
  BlockHarness at_zero(make_block("jtraj", "{q0: 0, qf: 1, duration: 2}"), {});
  EXPECT_EQ(at_zero.breakpoints(10), (std::vector<double>{2}));
}

TEST(JtrajBlock, RefusesBadParameters) {
  EXPECT_TRUE(refused_with("jtraj", "{q0: 0, qf: 1, duration: 0}", {}, "must be > 0"));
  EXPECT_TRUE(refused_with("jtraj", "{q0: 0, qf: 1, duration: -1}", {}, "must be > 0"));
  EXPECT_TRUE(refused_with("jtraj", "{q0: [0, 1], qf: [1, 2, 3], duration: 1}", {}, "qf"));
  EXPECT_TRUE(refused_with("jtraj", "{q0: [0, 1], qf: 1, duration: 1, qd0: [1, 2, 3]}", {}, "qd0"));
  EXPECT_TRUE(refused_with("jtraj", "{q0: 0, qf: 1, duration: 1, t_start: -1}", {}, "t_start"));
  EXPECT_TRUE(refused_with("jtraj", "{q0: 0, duration: 1}", {}, "qf"));
}

}  // namespace
}  // namespace blocksim
