// A Cartesian trajectory between two poses, as the Robotics Toolbox's ctraj: the tool's origin moves on the
// straight line and its orientation turns about one fixed axis (the geodesic, quaternion slerp), both by the
// same rest-to-rest quintic of time, so robot_ik can follow it and the speed is zero at both ends.
#include "blocks/framework/registry.hpp"

#include <cmath>
#include <string>

#include "blocks/math/broadcast.hpp"
#include "blocks/sources/quintic.hpp"

namespace blocksim {

namespace {

class Ctraj final : public Block {
 public:
  explicit Ctraj(const Params& p) : t0_(p.real("t_start")), duration_(p.real("duration")) {
    if (!(duration_ > 0)) p.fail("duration", "must be > 0 s");
    const Eigen::Matrix4d T0 = pose(p, "T0"), T1 = pose(p, "T1");
    position_only_ = pose_width(p, "T0") == 3;
    if (pose_width(p, "T1") != pose_width(p, "T0"))
      p.fail("T1", "must be of the same kind as T0 (both 4x4 poses, or both 3-vector positions)");
    p0_ = T0.topRightCorner<3, 1>();
    dp_ = T1.topRightCorner<3, 1>() - p0_;
    R0_ = T0.topLeftCorner<3, 3>();
    const Eigen::AngleAxisd turn(R0_.transpose() * T1.topLeftCorner<3, 3>());
    axis_ = turn.axis();
    angle_ = turn.angle();
    axis_base_ = R0_ * axis_;
    const int w = position_only_ ? 3 : 16;
    add_output("T", w, {"tool pose, 4x4 row-major (or its position, 3)", "16 or 3"});
    add_output("v", w == 3 ? 3 : 6,
               {"velocity: linear (m/s), then angular (rad/s), in the base frame", "6 or 3"});
    add_output("a", w == 3 ? 3 : 6, {"acceleration: linear, then angular, in the base frame", "6 or 3"});
  }

  void outputs(const BlockIo& io) const override {
    const double tau = std::clamp((io.t - t0_) / duration_, 0.0, 1.0);
    const QuinticPoint s = smoothstep(tau);
    // The quintic's slope and curvature vanish at both ends, so the clamped tau gives rest outside the
    // motion.
    const double sd = s.dp / duration_, sdd = s.ddp / (duration_ * duration_);
    auto T = io.out(0), v = io.out(1), a = io.out(2);
    const Eigen::Vector3d p = p0_ + s.p * dp_;
    for (int i = 0; i < 3; ++i) {
      v[static_cast<size_t>(i)] = sd * dp_(i);
      a[static_cast<size_t>(i)] = sdd * dp_(i);
    }
    if (position_only_) {
      for (int i = 0; i < 3; ++i) T[static_cast<size_t>(i)] = p(i);
      return;
    }
    const Eigen::Matrix3d R = R0_ * Eigen::AngleAxisd(s.p * angle_, axis_).toRotationMatrix();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T[static_cast<size_t>(4 * r + c)] = R(r, c);
      T[static_cast<size_t>(4 * r + 3)] = p(r);
      v[static_cast<size_t>(3 + r)] = sd * angle_ * axis_base_(r);
      a[static_cast<size_t>(3 + r)] = sdd * angle_ * axis_base_(r);
    }
    T[12] = T[13] = T[14] = 0;
    T[15] = 1;
  }

  void breakpoints(double t_end, std::vector<double>& times) const override {
    add_breakpoints(Eigen::Vector2d(t0_, t0_ + duration_), t_end, times);
  }

 private:
  static int pose_width(const Params& p, const char* name) {
    const Eigen::MatrixXd m = p.matrix(name);
    return m.size() == 3 ? 3 : 16;
  }

  // A 4x4 homogeneous transform with an orthonormal, right-handed rotation, or a 3-vector position (identity
  // rotation).
  static Eigen::Matrix4d pose(const Params& p, const char* name) {
    const Eigen::MatrixXd m = p.matrix(name);
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    if (m.size() == 3) {
      T.topRightCorner<3, 1>() = m.reshaped(3, 1);
      return T;
    }
    if (m.rows() != 4 || m.cols() != 4)
      p.fail(name, "must be a 4x4 pose (four rows of four) or a position [x, y, z]");
    T = m;
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if (!(T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).isZero(1e-12))
      p.fail(name, "must have a last row [0, 0, 0, 1]");
    if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9) || !(R.determinant() > 0))
      p.fail(name, "has a top-left 3x3 that is not a rotation (orthonormal, determinant +1, to 1e-9)");
    return T;
  }

  double t0_, duration_;
  bool position_only_ = false;
  Eigen::Vector3d p0_, dp_, axis_, axis_base_;
  Eigen::Matrix3d R0_;
  double angle_ = 0;
};

}  // namespace

BlockInfo ctraj_info() {
  return {.type = "ctraj",
          .doc = R"(Cartesian trajectory from pose T0 to pose T1, as the Robotics Toolbox's ctraj: over
          [t_start, t_start + duration] the tool's origin moves on the straight line between the two and its
          orientation turns about the one fixed axis that takes T0's to T1's (the shortest way, as quaternion
          slerp), both by the rest-to-rest quintic of time; before it the output rests at T0, after it at
          T1. T0 and T1 are 4x4 homogeneous transforms (four rows of four) or positions [x, y, z]. Output T
          is row-major, as robot_ik reads it; v and a are the linear then angular velocity and acceleration
          in the base frame.)",
          .params = {required_param("T0", ParamType::Matrix, "start pose (4x4) or position (3)"),
                     required_param("T1", ParamType::Matrix, "goal pose (4x4) or position (3)"),
                     required_param("duration", ParamType::Real, "time of the motion in s, > 0"),
                     param("t_start", ParamType::Real, "0", "time the motion starts, s").at_least(0)},
          .sample_time = SampleTime::Continuous,
          .example = "{T0: [0.5, 0, 0.3], T1: [0.5, 0.2, 0.3], duration: 2}",
          .make = factory<Ctraj>};
}

}  // namespace blocksim
