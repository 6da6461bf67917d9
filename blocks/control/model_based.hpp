#pragma once
// Base of the controllers built on the controller's own robot model (smc, ismc, computed_torque): all three
// apply a desired joint acceleration v through the model's inverse dynamics,
//   tau = M^(q) v + C^(q, qd) qd + g^(q) + F^(qd)
// (robot::controller_torque: one recursive Newton-Euler pass on the generic kernels; M^ and C^ qd + g^ + F^
// with generated dynamics, which the plant's forward dynamics can reuse through the run's memo). F^ is the
// drive friction of the controller's model, zero with rigid: true or a robot file without friction;
// docs/CONTROLLERS.md's "M^ v + C^ qd + g^" is the rigid case.
#include <memory>

#include "blocks/control/joint_controller.hpp"
#include "blocks/robot/robot_model_param.hpp"

namespace blocksim {

class ModelBasedController : public JointController {
 protected:
  ModelBasedController(const Params& p, const JointPortSet& ports)
      : JointController(ports, robot_model_joints(p)) {}

  void load_model(const Params& p) { model_ = load_robot_model(p, "model", n_); }

  // Inverse dynamics of the controller's model at the measured state (q, qd) for acceleration v
  // (robot::controller_torque: with generated dynamics, M v + h, whose M and h it leaves in the run's
  // memo, io.dynamics_memo(), for the plant's forward dynamics when it is the same model at the same state).
  robot::VectorJ inverse_dynamics(const BlockIo& io, const robot::VectorJ& v) const {
    return robot::controller_torque(*model_, ws_, io.vin(in_q), io.vin(in_qd), v, io.dynamics_memo());
  }

  std::shared_ptr<const robot::RobotModel> model_;

 private:
  // Scratch for the dynamics call inside const outputs(). A block instance belongs to one Context, and a
  // Context is used by one thread at a time (the engine's rule), so this is never shared between threads.
  mutable robot::Workspace ws_;
};

}  // namespace blocksim
