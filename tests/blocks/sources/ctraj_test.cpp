#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// Rodrigues' formula: the rotation by `angle` about the unit vector k.
Eigen::Matrix3d rodrigues(const Eigen::Vector3d& k, double angle) {
  Eigen::Matrix3d K;
  K << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(angle) * K + (1 - std::cos(angle)) * K * K;
}

// The rest-to-rest quintic of the time fraction u.
double quintic_s(double u) {
  return 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
}

Eigen::Matrix4d pose_out(const BlockHarness& h) {
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = h.output(0)[static_cast<size_t>(4 * r + c)];
  return T;
}

// T0: rotated 0.3 rad about z, at (0.5, 0.1, 0.2). T1: T0's rotation then 1.2 rad about (1, 2, 2)/3 (in
// T0's frame), at (0.2, -0.4, 0.6). Written out as YAML rows.
struct Poses {
  Eigen::Matrix4d T0 = Eigen::Matrix4d::Identity(), T1 = Eigen::Matrix4d::Identity();
  Eigen::Vector3d k{1.0 / 3, 2.0 / 3, 2.0 / 3};
  double angle = 1.2;
  Poses() {
    T0.topLeftCorner<3, 3>() = rodrigues(Eigen::Vector3d::UnitZ(), 0.3);
    T0.topRightCorner<3, 1>() << 0.5, 0.1, 0.2;
    T1.topLeftCorner<3, 3>() = T0.topLeftCorner<3, 3>() * rodrigues(k, angle);
    T1.topRightCorner<3, 1>() << 0.2, -0.4, 0.6;
  }
  static std::string yaml(const Eigen::Matrix4d& T) {
    std::ostringstream s;
    s.precision(17);
    s << "[";
    for (int r = 0; r < 4; ++r) {
      s << (r ? ", [" : "[");
      for (int c = 0; c < 4; ++c) s << (c ? ", " : "") << T(r, c);
      s << "]";
    }
    return s.str() + "]";
  }
  std::string params() const {
    return "{T0: " + yaml(T0) + ", T1: " + yaml(T1) + ", duration: 2, t_start: 0.5}";
  }
};

TEST(CtrajBlock, StraightLineAndOneAxisTurnByTheQuintic) {
  const Poses ps;
  BlockHarness h(make_block("ctraj", ps.params()), {});
  ASSERT_EQ(h.output_width(0), 16);
  ASSERT_EQ(h.output_width(1), 6);
  const Eigen::Vector3d p0 = ps.T0.topRightCorner<3, 1>(), p1 = ps.T1.topRightCorner<3, 1>();
  const Eigen::Matrix3d R0 = ps.T0.topLeftCorner<3, 3>();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> when(0.5, 2.5);
  for (int i = 0; i < 40; ++i) {
    const double t = when(rng), s = quintic_s((t - 0.5) / 2);
    h.outputs(t);
    const Eigen::Matrix4d T = pose_out(h);
    const Eigen::Vector3d p = T.topRightCorner<3, 1>();
    // On the line, at the fraction s of the way: its offset from the line is zero to 1e-12.
    EXPECT_LT((p - p0).cross(p1 - p0).norm(), 1e-12) << t;
    EXPECT_NEAR((p - p0).norm(), s * (p1 - p0).norm(), 1e-12) << t;
    EXPECT_LT((T.topLeftCorner<3, 3>() - R0 * rodrigues(ps.k, s * ps.angle)).norm(), 1e-12) << t;
    EXPECT_LT((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm(), 1e-15);
  }
  h.outputs(0.2);
  EXPECT_LT((pose_out(h) - ps.T0).norm(), 1e-12);
  h.outputs(2.5);
  EXPECT_LT((pose_out(h) - ps.T1).norm(), 1e-12);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(h.output(1)[i], 0);
}

// v and a against central differences of the pose: linear velocity of the origin, and the angular velocity
// w with [w]x = dR/dt R^T, in the base frame.
TEST(CtrajBlock, VelocityAndAccelerationAreTheDerivativesOfThePose) {
  const Poses ps;
  BlockHarness h(make_block("ctraj", ps.params()), {});
  const double dt = 1e-5;
  for (double t : {0.7, 1.2, 1.5, 2.3}) {
    const Eigen::Matrix4d Tm = (h.outputs(t - dt), pose_out(h));
    const std::vector<double> vm = h.output(1);
    const Eigen::Matrix4d Tp = (h.outputs(t + dt), pose_out(h));
    const std::vector<double> vp = h.output(1);
    h.outputs(t);
    const Eigen::Matrix4d T = pose_out(h);
    const Eigen::Matrix3d W =
        (Tp - Tm).topLeftCorner<3, 3>() / (2 * dt) * T.topLeftCorner<3, 3>().transpose();
    const Eigen::Vector3d v = (Tp - Tm).topRightCorner<3, 1>() / (2 * dt);
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(h.output(1)[static_cast<size_t>(i)], v(i), 1e-8) << t;
      EXPECT_NEAR(h.output(1)[static_cast<size_t>(3 + i)], w(i), 1e-8) << t;
    }
    for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(h.output(2)[i], (vp[i] - vm[i]) / (2 * dt), 1e-6) << t;
  }
}

TEST(CtrajBlock, PositionsOnlyMoveTheOriginOnTheLine) {
  BlockHarness h(make_block("ctraj", "{T0: [0.5, 0, 0.3], T1: [0.5, 0.2, 0.3], duration: 2}"), {});
  ASSERT_EQ(h.output_width(0), 3);
  ASSERT_EQ(h.output_width(1), 3);
  h.outputs(1.0);  // halfway: the middle point, at the quintic's peak speed 15/8 of the mean
  EXPECT_NEAR(h.output(0)[1], 0.1, 1e-15);
  EXPECT_EQ(h.output(0)[0], 0.5);
  EXPECT_NEAR(h.output(1)[1], 15.0 / 8 * 0.1, 1e-15);
  EXPECT_EQ(h.breakpoints(10), (std::vector<double>{2}));
}

TEST(CtrajBlock, RefusesBadParameters) {
  EXPECT_TRUE(refused_with("ctraj", "{T0: [0, 0, 0], T1: [1, 0, 0], duration: 0}", {}, "must be > 0"));
  EXPECT_TRUE(refused_with("ctraj", "{T0: [0, 0], T1: [1, 0, 0], duration: 1}", {}, "4x4 pose"));
  EXPECT_TRUE(refused_with("ctraj",
                           "{T0: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], T1: [1, 0, 0], "
                           "duration: 1}",
                           {}, "same kind"));
  EXPECT_TRUE(refused_with("ctraj",
                           "{T0: [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "
                           "T1: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], duration: 1}",
                           {}, "not a rotation"));
  EXPECT_TRUE(refused_with("ctraj",
                           "{T0: [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "
                           "T1: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], duration: 1}",
                           {}, "not a rotation"));  // a reflection
  EXPECT_TRUE(refused_with("ctraj",
                           "{T0: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]], "
                           "T1: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], duration: 1}",
                           {}, "last row"));
}

}  // namespace
}  // namespace blocksim
