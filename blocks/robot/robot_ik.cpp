// Inverse kinematics: a target tool position (3) or pose (16, row-major 4x4) -> joint angles q.
#include "blocks/framework/registry.hpp"

#include <limits>

#include "blocks/robot/robot_model_param.hpp"
#include "robot/robot.hpp"

namespace blocksim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Closed form (all eight PUMA branches) when the model is PUMA-like and the target a full pose; otherwise
// damped least squares from q0 (position only for a 3-vector target). An unreachable target or a numerical
// solve that does not converge writes NaN into q: the simulator then stops and names this block with the time
// (a singular wrist is not a failure: q4 = 0 and q6 take up the free rotation).
class RobotIk final : public Block {
 public:
  explicit RobotIk(const Params& p)
      : n_(robot_model_joints_or_all(p)), model_(load_robot_model(p, "model", n_)) {
    if (!robot::parse_puma_config(p.string("config"), config_))
      p.fail("config", "uses letters other than l/r (arm), u/d (elbow), n/f (wrist)");
    const Eigen::VectorXd q0 = p.vector("q0");
    if (q0.size() == 1)
      q0_ = robot::VectorJ::Constant(n_, q0(0));
    else if (q0.size() == n_)
      q0_ = q0;
    else
      p.fail("q0", "has " + std::to_string(q0.size()) + " values for " + std::to_string(n_) + " joints");
    add_input("target", kInherit, {"tool position (m), or 4x4 pose row-major", "3 or 16"});
    add_output("q", n_, {"joint angles (rad), in (-pi, pi]", "n"});
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    if (in[0] != 3 && in[0] != 16)
      p.fail_block(p.block_prefix() +
                   "input target must have width 3 (position) or 16 "
                   "(4x4 pose, row-major), not " +
                   std::to_string(in[0]));
    position_only_ = in[0] == 3;
    closed_form_ = !position_only_ && robot::is_puma_like(*model_);
  }

  void outputs(const BlockIo& io) const override {
    const auto u = io.in(0);
    robot::Pose T = robot::Pose::Identity();
    if (position_only_) {
      T.topRightCorner<3, 1>() << u[0], u[1], u[2];
    } else {
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) T(r, c) = u[static_cast<size_t>(4 * r + c)];
    }
    robot::IkResult res;
    if (closed_form_) {
      res = robot::ikine_puma(*model_, T, config_);
    } else {
      robot::DlsOptions o;
      o.position_only = position_only_;
      res = robot::ikine_dls(*model_, T, q0_, o);
    }
    const bool ok = res.status == robot::IkStatus::Ok || res.status == robot::IkStatus::Singular;
    auto q = io.out(0);
    for (int i = 0; i < n_; ++i) q[static_cast<size_t>(i)] = ok ? res.q[i] : kNaN;
  }

 private:
  int n_;
  std::shared_ptr<const robot::RobotModel> model_;
  robot::PumaConfig config_;
  robot::VectorJ q0_;
  bool position_only_ = false, closed_form_ = false;
};

}  // namespace

BlockInfo robot_ik_info() {
  BlockInfo info{
      .type = "robot_ik",
      .doc = R"(Inverse kinematics: target tool position (width 3) or pose (width 16, 4x4 row-major) ->
          joint angles. PUMA-like arms with a pose target use the closed form (branch chosen by config, as
          the Robotics Toolbox's ikine6s); other cases use damped least squares from q0. An unreachable
          target stops the run (NaN on q, naming this block).)",
      // model, joints, locked, payload, mass_scale (kinematics ignore the last two)
      .params = robot_model_params("model", "the robot", /*required=*/true, /*with_rigid=*/false,
                                       RobotModelRole::kinematics),
      .sample_time = SampleTime::Inherited,
      .example = "{model: puma560, joints: 3, q0: 0}",
      .make = factory<RobotIk>,
  };
  info.params.push_back(param("config", ParamType::String, "'lun'",
                              "branch: l/r arm, u/d elbow, n/f wrist (closed form only)"));
  info.params.push_back(param("q0", ParamType::Vector, "0",
                              "starting guess of the numerical solver (rad; one number for all joints)"));
  return info;
}

}  // namespace blocksim
