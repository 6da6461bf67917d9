#include "robot/model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "robot/kernels/dh.hpp"

namespace blocksim::robot {

namespace {

Eigen::Matrix3d rot_x(double c, double s) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

// Inertia about the origin of the frame the centre of mass c is given in (parallel axis theorem).
Eigen::Matrix3d about_origin(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic) {
  return Ic + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

struct Body {
  double m = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();  // about c
};

// Several rigid bodies given in one frame, as one body: total mass, common centre of mass, inertia about it.
Body lump(const std::vector<Body>& bodies) {
  Body out;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (const auto& b : bodies) out.m += b.m, h += b.m * b.c;
  if (out.m > 0) out.c = h / out.m;
  for (const auto& b : bodies) {
    const Eigen::Vector3d d = b.c - out.c;
    out.I += b.I + b.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  out.I = 0.5 * (out.I + out.I.transpose());  // keep it exactly symmetric
  return out;
}

Body transformed(const Link& l,
                 const Pose& T) {  // link l's body expressed in the frame T maps its frame into
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  return {l.mass, R * l.com + T.topRightCorner<3, 1>(), R * l.inertia * R.transpose()};
}

}  // namespace

const VectorJ* RobotModel::config(const std::string& config_name) const {
  for (const auto& [key, q] : configs)
    if (key == config_name) return &q;
  return nullptr;
}

std::vector<std::string> RobotModel::config_names() const {
  std::vector<std::string> out;
  for (const auto& c : configs) out.push_back(c.first);
  return out;
}

double encoder_resolution(const Link& link) {
  if (link.encoder_counts <= 0) return 0;
  return 2 * std::numbers::pi / (static_cast<double>(link.encoder_counts) * std::abs(link.G));
}

Pose link_transform(const RobotModel& model, int i, double q) {
  const Link& l = model.links[static_cast<size_t>(i)];
  Pose A;
  kernels::dh_transform(model.convention == Convention::Standard, l.type == JointType::Revolute, l.a,
                        std::cos(l.alpha), std::sin(l.alpha), l.d, l.theta, l.offset, q, A.data());
  return A;
}

void finalize(RobotModel& model) {
  if (model.n < 1 || model.n > kMaxJoints)
    throw std::invalid_argument("robot model: number of joints must be 1.." + std::to_string(kMaxJoints));
  const bool standard = model.convention == Convention::Standard;
  for (int i = 0; i < model.n; ++i) {
    const Link& l = model.links[static_cast<size_t>(i)];
    JointFrame& j = model.jf[static_cast<size_t>(i)];
    j.revolute = l.type == JointType::Revolute;
    // A standard-DH chain is a modified-DH chain whose twist and length are those of the previous row: joint
    // frame i = standard frame i-1 turned by Rz(theta_i) Tz(d_i), and Tx(a) commutes with Rx(alpha).
    double alpha = l.alpha, a = l.a;
    if (standard) {
      alpha = i == 0 ? 0.0 : model.links[static_cast<size_t>(i - 1)].alpha;
      a = i == 0 ? 0.0 : model.links[static_cast<size_t>(i - 1)].a;
    }
    j.ca = std::cos(alpha), j.sa = std::sin(alpha), j.a = a;
    j.fixed = j.revolute ? l.d : l.theta;
    j.cf = std::cos(l.theta), j.sf = std::sin(l.theta);
    j.offset = l.offset;
    // Inertial data: standard frame i = joint frame i . Tx(a_i) Rx(alpha_i).
    Eigen::Vector3d c = l.com;
    Eigen::Matrix3d Ic = l.inertia;
    if (standard) {
      const Eigen::Matrix3d R = rot_x(std::cos(l.alpha), std::sin(l.alpha));
      c = Eigen::Vector3d(l.a, 0, 0) + R * l.com;
      Ic = R * l.inertia * R.transpose();
    }
    j.m = l.mass;
    j.h = l.mass * c;
    j.Io = about_origin(l.mass, c, Ic);
    const double g = std::abs(l.G);
    j.jm_link = l.G * l.G * l.Jm;
    j.b_link = l.G * l.G * l.B;
    j.tc_pos_link = g * l.tc_pos;
    j.tc_neg_link = g * l.tc_neg;
  }
  for (int i = model.n; i < kMaxJoints; ++i) model.jf[static_cast<size_t>(i)] = JointFrame{};
  Pose last = Pose::Identity();
  if (standard) {
    const Link& l = model.links[static_cast<size_t>(model.n - 1)];
    last.topLeftCorner<3, 3>() = rot_x(std::cos(l.alpha), std::sin(l.alpha));
    last(0, 3) = l.a;
  }
  model.last_to_tool = last * model.tool;
  model.generated = nullptr;
  model.generated_key = 0;
}

RobotModel with_payload(const RobotModel& model, double mass_kg, const Eigen::Vector3d& offset) {
  if (!(mass_kg >= 0) || !std::isfinite(mass_kg)) throw std::invalid_argument("payload mass must be >= 0");
  RobotModel out = model;
  Link& last = out.links[static_cast<size_t>(out.n - 1)];
  // The tool frame is given relative to the last link's DH frame, so the point is tool * offset there.
  const Eigen::Vector3d p = model.tool.topLeftCorner<3, 3>() * offset + model.tool.topRightCorner<3, 1>();
  const Body b = lump({{last.mass, last.com, last.inertia}, {mass_kg, p, Eigen::Matrix3d::Zero()}});
  last.mass = b.m, last.com = b.c, last.inertia = b.I;
  finalize(out);
  return out;
}

RobotModel reduced(const RobotModel& model, int n, JointIn locked_q) {
  if (n < 1 || n > model.n)
    throw std::invalid_argument("reduced: joints must be 1.." + std::to_string(model.n));
  if (locked_q.size() != model.n - n)
    throw std::invalid_argument("reduced: " + std::to_string(model.n - n) + " locked joint angle(s) needed");
  RobotModel out = model;
  out.n = n;
  out.name = model.name + " (first " + std::to_string(n) + " joints)";
  // Frame of link n <- frame of each locked link, with the locked joints at their angles.
  std::vector<Body> bodies;
  const Link& keep = model.links[static_cast<size_t>(n - 1)];
  bodies.push_back({keep.mass, keep.com, keep.inertia});
  bool lumped = keep.lumped;
  Pose T = Pose::Identity();
  for (int k = n; k < model.n; ++k) {
    T = T * link_transform(model, k, locked_q[k - n]);
    bodies.push_back(transformed(model.links[static_cast<size_t>(k)], T));
    lumped = lumped || model.links[static_cast<size_t>(k)].lumped;
  }
  out.tool = T * model.tool;
  const Body b = lump(bodies);
  Link& last = out.links[static_cast<size_t>(n - 1)];
  last.mass = b.m, last.com = b.c, last.inertia = b.I, last.lumped = lumped;
  for (int k = n; k < kMaxJoints; ++k) out.links[static_cast<size_t>(k)] = Link{};
  for (auto& c : out.configs) c.second = VectorJ(c.second.head(n));
  finalize(out);
  return out;
}

RobotModel rigid_only(const RobotModel& model) {
  RobotModel out = without_friction(model);
  for (int i = 0; i < out.n; ++i) out.links[static_cast<size_t>(i)].Jm = 0;
  finalize(out);
  return out;
}

RobotModel without_friction(const RobotModel& model) {
  RobotModel out = model;
  for (int i = 0; i < out.n; ++i) {
    Link& l = out.links[static_cast<size_t>(i)];
    l.B = 0, l.tc_pos = 0, l.tc_neg = 0;
  }
  finalize(out);
  return out;
}

}  // namespace blocksim::robot
