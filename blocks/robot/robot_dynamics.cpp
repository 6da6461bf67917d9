// robot_dynamics: the plant. States q, q̇ of an n-joint chain; q̈ = M(q)⁻¹ (τ_applied + τ_dist − C(q,q̇)q̇ − g(q)
// − F(q̇)), τ_applied = clamp(τ, −τ_max, τ_max) by the robot file's drive limits (none with ideal: true);
// q_enc is q as the encoders report it.
#include "blocks/framework/registry.hpp"
#include "codegen/generated_models.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/robot/robot_model_param.hpp"
#include "robot/robot.hpp"

namespace blocksim {

namespace {

class RobotDynamics final : public Block {
 public:
  explicit RobotDynamics(const Params& p) {
    const int n = robot_model_joints(p) > 0 ? robot_model_joints(p) : full_joints(p);
    const double friction_scale = p.real("friction_scale");
    if (!(friction_scale >= 0)) p.fail("friction_scale", "must be >= 0");
    model_ = load_robot_model(p, "model", n, friction_scale);
    if (!p.boolean("friction")) {
      own_ = robot::without_friction(*model_);
      codegen::use_generated_dynamics(own_);
      model_ptr_ = &own_;
    } else {
      model_ptr_ = model_.get();
    }
    n_ = n;
    q0_ = initial(p, "q0");
    qd0_ = initial(p, "qd0");
    // The drives: torque limits and encoders of the robot file, none with ideal: true (the paper's arm).
    const bool ideal = p.boolean("ideal");
    tau_max_ = robot::VectorJ::Constant(n, std::numeric_limits<double>::infinity());
    resolution_ = robot::VectorJ::Zero(n);
    for (int i = 0; i < n && !ideal; ++i) {
      const robot::Link& link = model_ptr_->links[static_cast<size_t>(i)];
      tau_max_(i) = link.tau_max;
      resolution_(i) = robot::encoder_resolution(link);
      limited_ = limited_ || std::isfinite(link.tau_max);
    }
    // outputs() reads tau (for tau_applied) but q, qd and q_enc come from the states alone: a controller ->
    // plant -> controller loop is no algebraic loop.
    add_input("tau", n, {"commanded joint torques (N m), clamped by the drives to the file's tau_max", "n"},
              /*feedthrough=*/true);
    add_input("tau_dist", n,
              {"disturbance torques, added to the applied torque, not limited (optional)", "n"},
              /*feedthrough=*/false, /*optional=*/true);
    add_output("q", n, {"joint angles (rad)", "n"}, /*feedthrough=*/false);
    add_output("qd", n, {"joint rates (rad/s)", "n"}, /*feedthrough=*/false);
    add_output("q_enc", n,
               {"joint angles as the encoders report them: q rounded to the nearest multiple of 2 pi / "
                "(encoder_counts |G|) (q without encoders or with ideal: true)",
                "n"},
               /*feedthrough=*/false);
    add_output("tau_applied", n,
               {"the torques the drives applied: clamp(tau, -tau_max, tau_max) (tau without limits or with "
                "ideal: true; tau_dist not included)",
                "n"},
               /*feedthrough=*/true);
    set_states(2 * n, 0);
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& /*p*/) override { in[1] = n_; }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    for (int i = 0; i < n_; ++i) x[static_cast<size_t>(i)] = q0_(i), x[static_cast<size_t>(n_ + i)] = qd0_(i);
  }

  // q_enc and tau_applied only when something reads them: this runs at every solver stage, and a closed
  // loop on exact angles reads neither. q and qd in loops of their own, which the compiler turns into
  // two-double stores: the controller reads them right away two at a time, and a pair of single stores
  // read back as one pair stalls the load until both have retired.
  void outputs(const BlockIo& io) const override {
    const double* x = io.x().data();
    const auto tau = io.in(0);
    double *q = io.out(0).data(), *qd = io.out(1).data();
    for (int i = 0; i < n_; ++i) q[i] = x[i];
    for (int i = 0; i < n_; ++i) qd[i] = x[n_ + i];
    if (io.output_read(2)) {
      const auto q_enc = io.out(2);
      for (int i = 0; i < n_; ++i)
        q_enc[static_cast<size_t>(i)] = robot::encoder_reading(x[i], resolution_(i));
    }
    if (io.output_read(3)) {
      const auto applied = io.out(3);
      for (int i = 0; i < n_; ++i) applied[static_cast<size_t>(i)] = drive(tau[static_cast<size_t>(i)], i);
    }
  }

  void derivatives(const BlockIo& io) const override {
    const double* x = io.x().data();
    const Eigen::Map<const Eigen::VectorXd> q(x, n_), qd(x + n_, n_);
    robot::VectorJ tau;
    if (limited_) {
      // The drives saturate the command; the disturbance is external and is not limited.
      tau.resize(n_);
      const auto cmd = io.in(0), dist = io.in(1);
      for (int i = 0; i < n_; ++i)
        tau(i) = drive(cmd[static_cast<size_t>(i)], i) + dist[static_cast<size_t>(i)];
    } else {
      tau = io.vin(0) + io.vin(1);
    }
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

  // What drive i applies for the command u: u clamped to +-tau_max (u itself when unlimited).
  double drive(double u, int i) const { return std::clamp(u, -tau_max_(i), tau_max_(i)); }

  std::shared_ptr<const robot::RobotModel> model_;
  robot::RobotModel own_;
  const robot::RobotModel* model_ptr_ = nullptr;
  int n_ = 0;
  robot::VectorJ q0_, qd0_;
  robot::VectorJ tau_max_;     // per joint, infinity: unlimited
  robot::VectorJ resolution_;  // encoder resolution per joint (rad), 0: exact angle
  bool limited_ = false;       // some joint has a finite tau_max
  // Scratch for the dynamics: a block instance belongs to one Context, used by one thread at a time, so this
  // is per-run working memory like the Context's own buffers, never shared state between runs.
  mutable robot::Workspace ws_;
  mutable robot::VectorJ qdd_;
};

}  // namespace

BlockInfo robot_dynamics_info() {
  BlockInfo info{
      .type = "robot_dynamics",
      .doc = R"(Rigid-body dynamics of a serial robot (the plant): M(q) q'' + C(q,q') q' + g(q) + F(q') =
          tau_applied + tau_dist, with motor inertia G^2 Jm in M and viscous + Coulomb drive friction F.
          States q, q'; forward dynamics by the inertia matrix and Cholesky. The drives obey the robot
          file: tau_applied = clamp(tau, -tau_max, tau_max) per joint where the file gives tau_max (the
          disturbance tau_dist is external and not limited), and q_enc is q rounded to the encoder's joint
          resolution 2 pi / (encoder_counts |G|) where the file gives encoder_counts. ideal: true removes
          both (the paper's idealised arm). q, qd and q_enc are computed from the states alone (no direct
          feedthrough), tau_applied from tau (direct feedthrough), so a controller -> plant -> controller
          loop is no algebraic loop. A mass matrix that is not positive definite stops the run.)",
      .params = robot_model_params("model", "the robot", true, false),
      .sample_time = SampleTime::Continuous,
      .example = "{model: puma560, joints: 3, payload: 1}",
      .make = factory<RobotDynamics>,
  };
  info.params[0].doc =
      "robot file: a name (puma560) found next to the diagram, in its robots/ or ../robots/ folder or "
      "in ./diagrams/robots, or a path relative to the diagram";
  info.params[1].doc = "driven joints n: the robot's first n, the others locked (default: all)";
  info.params[3].doc = "point mass (kg) carried at the tool frame";
  info.params[4].doc = "multiplies the link masses and inertias";
  info.params.push_back(param("q0", ParamType::Vector, "0", "initial joint angles (rad)"));
  info.params.push_back(param("qd0", ParamType::Vector, "0", "initial joint rates (rad/s)"));
  info.params.push_back(param("friction", ParamType::Bool, "true", "include drive friction"));
  info.params.push_back(param("friction_scale", ParamType::Real, "1",
                              "multiplies the drives' viscous and Coulomb friction (>= 0): a plant "
                              "whose friction differs from the data the controller knows")
                            .at_least(0));
  info.params.push_back(
      param("ideal", ParamType::Bool, "false",
            "true: ignore the robot file's drive limits tau_max and encoders encoder_counts "
            "(tau_applied = tau, q_enc = q): the paper's idealised arm"));
  return info;
}

}  // namespace blocksim
