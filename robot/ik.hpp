#pragma once
// Inverse kinematics: the closed-form PUMA 560 solution (Paul & Zhang's geometry, eight branches chosen as in
// the Robotics Toolbox's ikine6s) and a damped-least-squares solver for any chain. Failures are reported in
// the status, never as NaN; these functions do not allocate.
#include <string_view>

#include "robot/model.hpp"

namespace blocksim::robot {

enum class IkStatus {
  Ok,
  Unreachable,   // the target is out of the arm's reach (no real solution)
  Singular,      // wrist singularity (q5 = 0): q4 + q6 is fixed, q4 was set to 0; q is valid but not unique
  NotConverged,  // numerical IK stopped at its iteration limit
  Unsupported,   // closed form asked of a chain that is not PUMA-like
  BadConfig,     // configuration string with letters other than l/r, u/d, n/f
};

struct IkResult {
  IkStatus status = IkStatus::Ok;
  VectorJ q;                 // finite whenever status is Ok or Singular (or NotConverged: the last iterate)
  const char* message = "";  // static text, for error reports
  double error = 0;          // final pose error norm (numerical IK)
  int iterations = 0;
};

// 'l'/'r' arm left/right, 'u'/'d' elbow up/down, 'n'/'f' wrist no-flip/flip; later letters win, missing
// letters default to "lun". Returns false on any other letter.
struct PumaConfig {
  bool left = true, up = true, flip = false;
};
bool parse_puma_config(std::string_view text, PumaConfig& out);

// True when the model is a standard-DH 6R arm of the PUMA 560 geometry (alpha = +-pi/2, 0, -+pi/2, +-pi/2,
// -+pi/2, 0 pattern of mdl_puma560, a1 = d2 = a4 = a5 = d5 = 0, a6 = 0): what ikine_puma solves.
bool is_puma_like(const RobotModel& model);

// Closed-form IK of world <- tool pose T. Angles in (-pi, pi] before the model's offsets are removed.
IkResult ikine_puma(const RobotModel& model, const Pose& T, const PumaConfig& config);

struct DlsOptions {
  int max_iterations = 500;
  double tolerance = 1e-10;    // on the pose error norm (m and rad mixed, as the toolbox does)
  double lambda = 1e-3;        // initial damping; adapted Levenberg-Marquardt style
  bool position_only = false;  // match only the tool origin (chains with fewer than 6 joints)
};
// Damped least squares from q0; the status is NotConverged when the tolerance was not reached.
IkResult ikine_dls(const RobotModel& model, const Pose& T, JointIn q0, const DlsOptions& options = {});

const char* to_string(IkStatus s);

}  // namespace blocksim::robot
