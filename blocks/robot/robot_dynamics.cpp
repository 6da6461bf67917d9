#include "blocks/robot/robot_dynamics.hpp"

#include <limits>

#include "blocks/robot/robot_model_param.hpp"
#include "robot/robot.hpp"

namespace blocksim {

namespace {

class RobotDynamics final : public Block {
 public:
  explicit RobotDynamics(const Params& p) {
    const int n = robot_model_joints(p) > 0 ? robot_model_joints(p) : full_joints(p);
    model_ = load_robot_model(p, "model", n);
    if (!p.boolean("friction")) {
      own_ = robot::without_friction(*model_);
      model_ptr_ = &own_;
    } else {
      model_ptr_ = model_.get();
    }
    n_ = n;
    q0_ = initial(p, "q0");
    qd0_ = initial(p, "qd0");
    add_input("tau", n, /*feedthrough=*/false);
    add_input("tau_dist", n, /*feedthrough=*/false, /*optional=*/true);
    add_output("q", n);
    add_output("qd", n);
    set_states(2 * n, 0);
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/) override { in[1] = n_; }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    for (int i = 0; i < n_; ++i) x[static_cast<size_t>(i)] = q0_(i), x[static_cast<size_t>(n_ + i)] = qd0_(i);
  }

  void outputs(const BlockIo& io) const override {
    const auto x = io.x();
    auto q = io.out(0), qd = io.out(1);
    for (int i = 0; i < n_; ++i)
      q[static_cast<size_t>(i)] = x[static_cast<size_t>(i)],
      qd[static_cast<size_t>(i)] = x[static_cast<size_t>(n_ + i)];
  }

  void derivatives(const BlockIo& io) const override {
    const double* x = io.x().data();
    const Eigen::Map<const Eigen::VectorXd> q(x, n_), qd(x + n_, n_);
    const robot::VectorJ tau = io.vin(0) + io.vin(1);
    const bool ok = robot::fdyn(*model_ptr_, ws_, q, qd, tau, qdd_);
    if (!ok) io.fault("the mass matrix is not positive definite");
    auto xdot = io.xdot();
    for (int i = 0; i < n_; ++i) {
      xdot[static_cast<size_t>(i)] = qd(i);
      // A mass matrix that is not positive definite has no forward dynamics: NaN makes the simulator stop,
      // and the fault above gives it the reason.
      xdot[static_cast<size_t>(n_ + i)] = ok ? qdd_(i) : std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  static int full_joints(const Params& p) { return load_full_robot_model(p, "model")->n; }

  robot::VectorJ initial(const Params& p, const std::string& name) const {
    const Eigen::VectorXd v = p.vector(name);
    if (v.size() == 1) return robot::VectorJ::Constant(n_, v(0));
    if (v.size() != n_)
      p.fail(name, "has " + std::to_string(v.size()) + " values for " + std::to_string(n_) + " joints");
    return v;
  }

  std::shared_ptr<const robot::RobotModel> model_;
  robot::RobotModel own_;
  const robot::RobotModel* model_ptr_ = nullptr;
  int n_ = 0;
  robot::VectorJ q0_, qd0_;
  // Scratch for the dynamics: a block instance belongs to one Context, used by one thread at a time, so this
  // is per-run working memory like the Context's own buffers, never shared state between runs.
  mutable robot::Workspace ws_;
  mutable robot::VectorJ qdd_;
};

}  // namespace

BlockInfo robot_dynamics_info() {
  BlockInfo info;
  info.type = "robot_dynamics";
  info.kind = "robot";
  info.doc =
      "Rigid-body dynamics of a serial robot (the plant): M(q) q'' + C(q,q') q' + g(q) + F(q') = tau + "
      "tau_dist, "
      "with motor inertia G^2 Jm in M and viscous + Coulomb drive friction F. States q, q'; forward dynamics "
      "by the inertia matrix and Cholesky. A mass matrix that is not positive definite stops the run.";
  info.params = robot_model_params("model", "the robot", true, false);
  info.params[0].doc =
      "robot file: a name (puma560) found next to the diagram, in its robots/ or ../robots/ folder or "
      "in ./diagrams/robots, or a path relative to the diagram";
  info.params[1].doc = "driven joints n: the robot's first n, the others locked (default: all)";
  info.params[3].doc = "point mass (kg) carried at the tool frame";
  info.params[4].doc = "multiplies the link masses and inertias";
  info.params.push_back(
      {.name = "q0", .type = ParamType::Vector, .default_yaml = "0", .doc = "initial joint angles (rad)"});
  info.params.push_back(
      {.name = "qd0", .type = ParamType::Vector, .default_yaml = "0", .doc = "initial joint rates (rad/s)"});
  info.params.push_back(
      {.name = "friction", .type = ParamType::Bool, .default_yaml = "true", .doc = "include drive friction"});
  info.inputs = {{"tau", "n", "joint torques (N m)"},
                 {"tau_dist", "n", "disturbance torques, added to tau (optional)"}};
  info.outputs = {{"q", "n", "joint angles (rad)"}, {"qd", "n", "joint rates (rad/s)"}};
  info.sample_time = "continuous";
  info.make = [](const Params& p) { return std::make_unique<RobotDynamics>(p); };
  return info;
}

}  // namespace blocksim
