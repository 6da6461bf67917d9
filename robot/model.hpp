#pragma once
// The robot as data (Robotics Toolbox style): a serial chain described by a DH table plus the dynamic
// parameters of each link and its drive. Constant once built; algorithms take it by const reference together
// with a per-thread Workspace (Pinocchio's Model/Data split).
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "robot/generated_dynamics.hpp"
#include "robot/types.hpp"

namespace blocksim::robot {

enum class Convention {
  Standard,  // A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); frame i at the far end of link i
  Modified,  // Craig: A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i); row i holds alpha_{i-1}, a_{i-1}
};
enum class JointType { Revolute, Prismatic };

struct Link {
  JointType type = JointType::Revolute;
  // DH row in the model's convention. For a revolute joint theta = q + offset and d is fixed; for a prismatic
  // joint d = q + offset and theta is fixed.
  double a = 0, alpha = 0, d = 0, theta = 0, offset = 0;
  double qmin = -std::numeric_limits<double>::infinity();
  double qmax = std::numeric_limits<double>::infinity();
  // Rigid body, in the link's own DH frame: mass, centre of mass, inertia tensor about the centre of mass.
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  // True for identified ("lumped") inertias that no physical body has, like link 1 of the Robotics Toolbox
  // PUMA 560 (only Iyy, the inertia about the joint axis, is known): the triangle-inequality check is
  // skipped.
  bool lumped = false;
  // Drive, referred to the motor side as in the Robotics Toolbox: motor inertia Jm, gear ratio G (link speed
  // = motor speed / G), viscous friction B, Coulomb friction tc_pos (used when qd > 0, >= 0) and tc_neg (qd <
  // 0,
  // <= 0). On the link side they become G^2 Jm, G^2 B and |G| Tc.
  double Jm = 0, G = 1, B = 0, tc_pos = 0, tc_neg = 0;
  // Drive limits and sensing. tau_max: the largest torque (force, prismatic) the drive applies at the joint
  // (> 0; infinity = unlimited). encoder_counts: counts per motor revolution of the position encoder (0 =
  // none: the angle is known exactly); the joint-side resolution is 2 pi / (counts |G|) (encoder_resolution).
  double tau_max = std::numeric_limits<double>::infinity();
  long long encoder_counts = 0;
};

// The joint-side resolution of a link's encoder, 2 pi / (encoder_counts |G|) rad (m for a prismatic joint);
// 0 when the link has no encoder.
double encoder_resolution(const Link& link);

// What an encoder of that joint-side resolution reports for the angle q: the nearest multiple of the
// resolution, halves away from zero (std::round), q itself for resolution 0. The same value as
// std::round(q / resolution) * resolution, computed without a library call (the plant evaluates it for every
// joint at every solver stage): the conversion truncates, q / r - trunc is exact, and copysign keeps the
// sign of a zero.
inline double encoder_reading(double q, double resolution) {
  if (!(resolution > 0)) return q;
  const double v = q / resolution;
  if (!(std::abs(v) < 0x1p52)) return std::round(v) * resolution;  // whole already, or Inf / NaN
  const double whole = static_cast<double>(static_cast<long long>(v));
  const double fraction = v - whole;
  const double rounded = whole + static_cast<double>(fraction >= 0.5) - static_cast<double>(fraction <= -0.5);
  return std::copysign(rounded, v) * resolution;
}

// What the dynamics kernels read, computed once by finalize(): every chain is handled in joint frames (the
// modified-DH frame of each link, z on its joint axis), into which standard-DH inertial data are transformed.
struct JointFrame {
  bool revolute = true;
  double ca = 1, sa = 0, a = 0;  // the fixed part Rx(alpha) Tx(a) from the previous joint frame
  double fixed = 0;              // d of a revolute joint, theta of a prismatic one
  double cf = 1, sf = 0;         // cos/sin of a prismatic joint's fixed theta
  double offset = 0;
  double m = 0;                                  // mass
  Eigen::Vector3d h = Eigen::Vector3d::Zero();   // first moment m * c (joint frame)
  Eigen::Matrix3d Io = Eigen::Matrix3d::Zero();  // rotational inertia about the joint frame origin
  double jm_link = 0, b_link = 0, tc_pos_link = 0, tc_neg_link = 0;  // drive, link side
};

struct RobotModel {
  std::string name;
  Convention convention = Convention::Standard;
  int n = 0;  // number of joints, 1..kMaxJoints
  std::array<Link, kMaxJoints> links{};
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  // gravitational acceleration in the base frame
  Pose base = Pose::Identity();                            // world <- frame 0
  Pose tool = Pose::Identity();                            // last link frame <- tool (end-effector) frame
  std::vector<std::pair<std::string, VectorJ>> configs;    // named configurations (qz, qr, ...)

  // Filled by finalize(); kernels read only these.
  std::array<JointFrame, kMaxJoints> jf{};
  Pose last_to_tool = Pose::Identity();  // last joint frame <- tool frame
  // Compiled dynamics for exactly this model (codegen::use_generated_dynamics), or nullptr: the generic
  // kernels. finalize() clears it, so a model edited and finalized again never keeps code for another one.
  const GeneratedDynamics* generated = nullptr;
  // Gravity in frame 0, where the dynamics' recursions start (base rotation applied).
  Eigen::Vector3d gravity_in_frame0() const { return base.topLeftCorner<3, 3>().transpose() * gravity; }
  // With `generated`: one number per distinct set of the values that code reads (the joint frames'
  // inertial and drive data), the same for two models exactly when those are the same to the bit, so a
  // result computed for one is valid for the other (robot/factors_memo.hpp). 0 otherwise.
  unsigned generated_key = 0;

  const VectorJ* config(const std::string& config_name) const;  // nullptr when absent
  std::vector<std::string> config_names() const;
};

// Recomputes the derived data. The loader and the transforms below call it; call it after editing a model by
// hand. Throws std::invalid_argument when n is outside 1..kMaxJoints.
void finalize(RobotModel& model);

// A point mass at the tool frame origin (offset = 0) or at `offset` in the tool frame, rigidly added to the
// last link. mass_kg >= 0.
RobotModel with_payload(const RobotModel& model, double mass_kg,
                        const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());

// The first n joints; joints n+1.. are locked at `locked_q` (one value per locked joint) and their links are
// lumped onto link n as one rigid body. The tool becomes the old tool seen from link n, so the end effector
// is where the full model puts it with those joints locked. Drives of locked joints are dropped.
RobotModel reduced(const RobotModel& model, int n, JointIn locked_q);

// No motor inertia and no friction: the rigid-body model only.
RobotModel rigid_only(const RobotModel& model);
// Motor inertia kept, friction removed.
RobotModel without_friction(const RobotModel& model);

// Link transform A_i(q_i) (frame i-1 <- frame i) in the model's convention.
Pose link_transform(const RobotModel& model, int i, double q);

}  // namespace blocksim::robot
