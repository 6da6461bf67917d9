#include "robot/ik.hpp"

#include <cmath>
#include <numbers>

#include "robot/kinematics.hpp"

namespace blocksim::robot {

namespace {

constexpr double kPi = std::numbers::pi;

bool near(double x, double v) {
  return std::abs(x - v) < 1e-9;
}

double wrap(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

Pose inverse(const Pose& T) {
  Pose out = Pose::Identity();
  const Eigen::Matrix3d Rt = T.topLeftCorner<3, 3>().transpose();
  out.topLeftCorner<3, 3>() = Rt;
  out.topRightCorner<3, 1>() = -Rt * T.topRightCorner<3, 1>();
  return out;
}

IkResult fail(IkStatus s, const char* msg, int n) {
  IkResult r;
  r.status = s;
  r.message = msg;
  r.q = VectorJ::Zero(n);
  return r;
}

}  // namespace

bool parse_puma_config(std::string_view text, PumaConfig& out) {
  PumaConfig c;
  for (char ch : text) {
    switch (ch) {
      case 'l':
        c.left = true;
        break;
      case 'r':
        c.left = false;
        break;
      case 'u':
        c.up = true;
        break;
      case 'd':
        c.up = false;
        break;
      case 'n':
        c.flip = false;
        break;
      case 'f':
        c.flip = true;
        break;
      default:
        return false;
    }
  }
  out = c;
  return true;
}

bool is_puma_like(const RobotModel& m) {
  if (m.convention != Convention::Standard || m.n != 6) return false;
  for (int i = 0; i < 6; ++i)
    if (m.links[static_cast<size_t>(i)].type != JointType::Revolute) return false;
  const auto& L = m.links;
  const double h = kPi / 2;
  return near(L[0].alpha, h) && near(L[1].alpha, 0) && near(L[2].alpha, -h) && near(L[3].alpha, h) &&
         near(L[4].alpha, -h) && near(L[3].a, 0) && near(L[4].a, 0) && near(L[4].d, 0) && L[1].a > 0;
}

// Geometry (standard DH, alpha = pi/2, 0, -pi/2, pi/2, -pi/2, alpha6): the wrist centre is the common origin
// of frames 4 and 5. In frame 1 it lies at X = a1 + a2 c2 + a3 c23 - d4 s23, Y = a2 s2 + a3 s23 + d4 c23, Z =
// d2 + d3, so that (px, py) = Rz(q1) (X, -Z) and pz = d1 + Y. The arm is "right" when X >= 0 (the Robotics
// Toolbox's q = 0 is a right-arm pose), the elbow is "up" when it lies above the shoulder-wrist line, and the
// wrist R36 = Rz(q4) Ry(-q5) Rz(q6) has "no flip" with q5 >= 0 (these choices reproduce the toolbox's
// published ikine6s solutions, see tests/robot/reference_test.cpp).
IkResult ikine_puma(const RobotModel& m, const Pose& T, const PumaConfig& cfg) {
  if (!is_puma_like(m))
    return fail(IkStatus::Unsupported, "closed-form IK needs a standard-DH PUMA-like 6R arm", m.n);
  const auto& L = m.links;
  const double a1 = L[0].a, d1 = L[0].d, a2 = L[1].a, d2 = L[1].d, a3 = L[2].a, d3 = L[2].d, d4 = L[3].d;
  // Joint frame B6 = frame 5 . Rz(theta6) Tz(d6): remove the tool and the last row's Tx(a6) Rx(alpha6).
  Pose tail = Pose::Identity();
  tail.topLeftCorner<3, 3>() = Eigen::AngleAxisd(L[5].alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
  tail(0, 3) = L[5].a;
  const Pose B6 = inverse(m.base) * T * inverse(m.tool) * inverse(tail);
  const Eigen::Vector3d pw = B6.topRightCorner<3, 1>() - L[5].d * B6.block<3, 1>(0, 2);

  const double Z = d2 + d3;
  const double r2 = pw.x() * pw.x() + pw.y() * pw.y();
  double s = r2 - Z * Z;
  if (s < -1e-12 * std::max(1.0, r2))
    return fail(IkStatus::Unreachable, "target too close to the axis of joint 1 (inside the shoulder offset)",
                6);
  s = std::max(s, 0.0);
  const double X = cfg.left ? -std::sqrt(s) : std::sqrt(s);
  std::array<double, 6> th{};
  th[0] = std::atan2(pw.y(), pw.x()) - std::atan2(-Z, X);

  const double Xp = X - a1, Y = pw.z() - d1;
  const double R3 = std::hypot(a3, d4), beta = std::atan2(d4, a3);
  const double D = (Xp * Xp + Y * Y - a2 * a2 - R3 * R3) / (2 * a2 * R3);
  if (std::abs(D) > 1 + 1e-10) return fail(IkStatus::Unreachable, "target out of reach of the arm", 6);
  const double g_abs = std::acos(std::clamp(D, -1.0, 1.0));
  const double sx = Xp >= 0 ? 1.0 : -1.0;
  const double gamma = (cfg.up ? -sx : sx) * g_abs;  // theta3 + beta
  th[2] = gamma - beta;
  th[1] = std::atan2(Y, Xp) - std::atan2(R3 * std::sin(gamma), a2 + R3 * std::cos(gamma));

  Pose T03 = Pose::Identity();
  for (int i = 0; i < 3; ++i)
    T03 = T03 * link_transform(m, i, th[static_cast<size_t>(i)] - L[static_cast<size_t>(i)].offset);
  const Eigen::Matrix3d R = T03.topLeftCorner<3, 3>().transpose() * B6.topLeftCorner<3, 3>();
  const double s5 = std::hypot(R(0, 2), R(1, 2));
  IkResult res;
  res.status = IkStatus::Ok;
  if (s5 < 1e-10) {
    // q5 = 0 (or pi): only q4 + q6 (or q4 - q6) is determined. Report it, with q4 = 0.
    res.status = IkStatus::Singular;
    res.message = "wrist singularity (q5 = 0): q4 and q6 are not unique, q4 set to 0";
    th[3] = 0;
    th[4] = R(2, 2) > 0 ? 0.0 : kPi;
    th[5] = R(2, 2) > 0 ? std::atan2(R(1, 0), R(0, 0)) : std::atan2(R(1, 0), R(1, 1));
  } else {
    th[3] = std::atan2(-R(1, 2), -R(0, 2));
    th[4] = std::atan2(s5, R(2, 2));
    th[5] = std::atan2(-R(2, 1), R(2, 0));
    if (cfg.flip) th[3] += kPi, th[4] = -th[4], th[5] += kPi;
  }
  res.q.resize(6);
  for (int i = 0; i < 6; ++i) res.q[i] = wrap(th[static_cast<size_t>(i)] - L[static_cast<size_t>(i)].offset);
  return res;
}

IkResult ikine_dls(const RobotModel& m, const Pose& T, JointIn q0, const DlsOptions& opt) {
  const int n = m.n;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  auto error = [&](const Pose& F, Vec6& e) {
    e.head<3>() = T.topRightCorner<3, 1>() - F.topRightCorner<3, 1>();
    const Eigen::AngleAxisd aa(
        Eigen::Matrix3d(T.topLeftCorner<3, 3>() * F.topLeftCorner<3, 3>().transpose()));
    e.tail<3>() = opt.position_only ? Eigen::Vector3d::Zero() : Eigen::Vector3d(aa.angle() * aa.axis());
    return e.norm();
  };
  IkResult res;
  res.q = q0;
  Vec6 e;
  double err = error(fkine(m, res.q), e);
  double lambda = opt.lambda;
  int it = 0;
  for (; it < opt.max_iterations && err > opt.tolerance; ++it) {
    Jacobian J = jacob0(m, res.q);
    if (opt.position_only) J.bottomRows<3>().setZero();
    // dq = J' (J J' + lambda^2 I)^-1 e (rows not matched are zero in J and e).
    const Mat6 A = J * J.transpose() + lambda * lambda * Mat6::Identity();
    const Vec6 x = A.ldlt().solve(e);
    const VectorJ q_new = res.q + J.transpose() * x;
    Vec6 e_new;
    const double err_new = error(fkine(m, q_new), e_new);
    if (std::isfinite(err_new) && err_new < err) {
      res.q = q_new, e = e_new, err = err_new;
      lambda = std::max(lambda * 0.3, 1e-12);
    } else {
      lambda *= 4;
      if (lambda > 1e8) break;
    }
  }
  for (int i = 0; i < n; ++i)
    if (m.links[static_cast<size_t>(i)].type == JointType::Revolute) res.q[i] = wrap(res.q[i]);
  res.error = err;
  res.iterations = it;
  res.status = err <= opt.tolerance ? IkStatus::Ok : IkStatus::NotConverged;
  if (res.status != IkStatus::Ok)
    res.message = "numerical IK did not converge (target unreachable or singular?)";
  return res;
}

const char* to_string(IkStatus s) {
  switch (s) {
    case IkStatus::Ok:
      return "ok";
    case IkStatus::Unreachable:
      return "unreachable";
    case IkStatus::Singular:
      return "singular";
    case IkStatus::NotConverged:
      return "not converged";
    case IkStatus::Unsupported:
      return "unsupported";
    case IkStatus::BadConfig:
      return "bad configuration";
  }
  return "?";
}

}  // namespace blocksim::robot
