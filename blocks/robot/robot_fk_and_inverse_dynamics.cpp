// robot_fk (q -> tool position, rotation vector, 4x4 pose) and robot_inverse_dynamics (q, q', q'' -> tau).
#include "blocks/framework/registry.hpp"

#include "blocks/robot/robot_model_param.hpp"
#include "robot/robot.hpp"

namespace blocksim {

namespace {

class RobotFk final : public Block {
 public:
  explicit RobotFk(const Params& p)
      : n_(robot_model_joints_or_all(p)), model_(load_robot_model(p, "model", n_)) {
    add_input("q", n_, {"joint angles (rad)", "n"});
    add_output("p", 3, {"tool position in the base frame (m)"});
    add_output("rotvec", 3, {"tool orientation as a rotation vector (axis times angle, rad)"});
    add_output("T", 16, {"the 4x4 pose, row-major"});
  }
  void outputs(const BlockIo& io) const override {
    const robot::Pose T = robot::fkine(*model_, io.vin(0));
    io.vout(0) = T.block<3, 1>(0, 3);
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(T.block<3, 3>(0, 0)));
    io.vout(1) = aa.angle() * aa.axis();
    auto t = io.out(2);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        t[static_cast<size_t>(4 * r + c)] = T(r, c);  // row-major, as written on paper
  }

 private:
  int n_;
  std::shared_ptr<const robot::RobotModel> model_;
};

class RobotInverseDynamics final : public Block {
 public:
  explicit RobotInverseDynamics(const Params& p)
      : n_(robot_model_joints_or_all(p)), model_(load_robot_model(p, "model", n_)) {
    add_input("q", n_, {"joint angles (rad)", "n"});
    add_input("qd", n_, {"joint rates (rad/s)", "n"});
    add_input("qdd", n_, {"joint accelerations", "n"});
    add_output("tau", n_, {"joint torques (N m)", "n"});
  }
  void outputs(const BlockIo& io) const override {
    io.vout(0) = robot::rne(*model_, ws_, io.vin(0), io.vin(1), io.vin(2));
  }

 private:
  int n_;
  std::shared_ptr<const robot::RobotModel> model_;
  mutable robot::Workspace ws_;  // per-Context scratch (one thread at a time), see robot_dynamics.cpp
};

}  // namespace

BlockInfo robot_fk_info() {
  return {.type = "robot_fk",
          .doc = R"(Forward kinematics: the tool frame of the robot at joint angles q (joints after the
              first n locked).)",
          // model, joints, locked, payload, mass_scale (kinematics ignore the last two)
          .params = robot_model_params("model", "the robot", /*required=*/true, /*with_rigid=*/false,
                                       RobotModelRole::kinematics),
          .sample_time = SampleTime::Inherited,
          .example = "{model: puma560}",
          .make = factory<RobotFk>};
}

BlockInfo robot_inverse_dynamics_info() {
  return {.type = "robot_inverse_dynamics",
          .doc = "Inverse dynamics by recursive Newton-Euler: tau = M(q) q'' + C(q,q') q' + g(q) + F(q').",
          .params = robot_model_params("model", "the robot", /*required=*/true, /*with_rigid=*/true,
                                       RobotModelRole::kinematics),
          .sample_time = SampleTime::Inherited,
          .example = "{model: puma560, joints: 3}",
          .make = factory<RobotInverseDynamics>};
}

}  // namespace blocksim
