#pragma once
// The robot model a block holds: the plant's, or the one a model-based controller *believes in* (smc, ismc,
// computed_torque, pid's gravity feed-forward). It is the controller's own copy, built from a robot file and
// the block's parameters, so it may differ from the plant's: a payload the controller assumes, scaled masses,
// or a rigid-body-only model. That is how model-mismatch studies are written in a diagram.
//
// Parameters (documented once here, listed in each block's BlockInfo by robot_model_params()):
//   <model param>  robot file: a path relative to the diagram, or a name ("puma560") looked up next to the
//                  diagram, then in robots/ and diagrams/robots/ of its folder and every folder above it,
//                  then ./diagrams/robots (robot::robot_search_dirs)
//   joints         optional; fixes the number of controlled joints n (else n comes from the wired inputs)
//   locked         angles of the joints after the first n (the wrist of a 3-joint study), default zeros
//   payload        point mass in kg at the tool frame that the controller assumes, default 0
//   mass_scale     multiplies every link's mass and inertia tensor (not the motors), default 1
//   rigid          true: no motor inertia and no friction in the controller's model, default false
#include <memory>
#include <string>
#include <vector>

#include "blocks/framework/params.hpp"
#include "robot/robot.hpp"

namespace blocksim {

// Whose model the parameters describe, for their catalogue lines: the plant's (the arm itself), a
// controller's (what it believes), or a kinematics block's.
enum class RobotModelRole { plant, controller, kinematics };

// The schema entries above. `model_param` is "model" (required) or "gravity_model" (optional, pid); `what`
// starts its doc line.
std::vector<ParamSpec> robot_model_params(const std::string& model_param, const std::string& what,
                                          bool required, bool with_rigid, RobotModelRole role);

// `joints` when given (0 otherwise): lets a block fix its port widths in its constructor.
int robot_model_joints(const Params& p);

// `joints` when given, else the robot's joints less those `locked` lists (1 when that leaves none, so that
// loading the model reports why): the width of q for the kinematics blocks (robot_fk, robot_ik, …). Throws
// the InputError of a robot file that cannot be loaded.
int robot_model_joints_or_all(const Params& p);

// The model with n joints, loaded once per diagram through Params::cache() (the key folds in the file's
// canonical path and every parameter above; robot::make_variant builds it). Throws InputError at the
// offending parameter: unknown robot (with "did you mean"), n larger than the robot, wrong number of locked
// angles, … `friction_scale` multiplies the drive friction (a plant whose friction differs from the data
// sheet's).
std::shared_ptr<const robot::RobotModel> load_robot_model(const Params& p, const std::string& model_param,
                                                          int n, double friction_scale = 1);

// The robot file's own model, all joints (what `joints` defaults to).
std::shared_ptr<const robot::RobotModel> load_full_robot_model(const Params& p,
                                                               const std::string& model_param);

}  // namespace blocksim
