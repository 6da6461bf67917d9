// Computed-torque control, the textbook model-based baseline: tau = M^(q_d'' - Kp e - Kd de) + C^ qd + g^.
#include "blocks/framework/registry.hpp"

#include "blocks/control/model_based.hpp"

namespace blocksim {

namespace {

// Feedback linearisation (Craig, Introduction to Robotics, 10.5; Siciliano et al., Robotics, 8.5.2): with an
// exact model the closed loop is e'' + Kd e' + Kp e = 0 per joint, whatever the arm's pose.
class ComputedTorque final : public ModelBasedController {
 public:
  explicit ComputedTorque(const Params& p) : ModelBasedController(p, JointPortSet{}) {}

  void setup(const Params& p, std::span<const int> /*in*/) override {
    kp_ = per_joint(p, "kp"), kd_ = per_joint(p, "kd");
    load_model(p);
  }

  void outputs(const BlockIo& io) const override {
    const robot::VectorJ e = io.vin(in_q) - io.vin(in_ref);
    const robot::VectorJ de = io.vin(in_qd) - io.vin(in_ref_d);
    const robot::VectorJ v = io.vin(in_ref_dd) - kp_.cwiseProduct(e) - kd_.cwiseProduct(de);
    io.vout(0) = inverse_dynamics(io, v);  // M^ v + C^ qd + g^ (+ F^)
    saturate(io.out(0));
  }

 private:
  Eigen::VectorXd kp_, kd_;
};

}  // namespace

BlockInfo computed_torque_info() {
  BlockInfo info{
      .type = "computed_torque",
      .doc = R"(Computed-torque control, the textbook model-based baseline: with e = q - q_d, de = qd -
          ref_d, tau = M^(q) (ref_dd - Kp e - Kd de) + C^(q, qd) qd + g^(q) + F^(qd), from the controller's
          own robot model (model, joints, locked, payload, mass_scale, rigid as for smc). With an exact
          model every joint follows e'' + Kd e' + Kp e = 0: Kp = w^2, Kd = 2 w is critically damped, e(t) =
          e0 (1 + w t) exp(-w t) after a step.)",
      .params = robot_model_params("model", "the controller's robot model", /*required=*/true,
                                   /*with_rigid=*/true, RobotModelRole::controller),
      .sample_time = SampleTime::ContinuousOrDiscrete,
      .example = "{model: puma560, joints: 3, kp: 100, kd: 20}",
      .make = factory<ComputedTorque>,
  };
  info.params.push_back(
      required_param("kp", ParamType::Vector, "position gain Kp (1/s^2; one number or one per joint)")
          .at_least(0));
  info.params.push_back(required_param("kd", ParamType::Vector, "velocity gain Kd (1/s)").at_least(0));
  info.params.push_back(tau_max_param());
  return info;
}

}  // namespace blocksim
