// Independent-joint PID, tau = -(Kp e + Ki int e + Kd de) (+ g(q) feed-forward), e = q - q_d: the paper's
// eq. 19 and Figure 3. Derivative through Simulink's filter N s/(s + N), or from the measured velocity;
// clamping anti-windup under a torque limit.
#include "blocks/framework/registry.hpp"

#include <memory>

#include "blocks/control/joint_controller.hpp"
#include "blocks/robot/robot_model_param.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

JointPortSet pid_ports() {
  JointPortSet ports;
  ports.ref_dd = false;  // a PID has no use for the desired acceleration
  ports.qd_optional = true;
  // Wiring qd (and ref_d) is allowed with the filtered derivative, so every controller of a diagram can be
  // wired the same way; they are read only with derivative: measured.
  ports.qd_doc = "measured joint velocities (optional; read only with derivative: measured)";
  ports.ref_d_doc = "desired joint velocities (optional, zeros; read only with derivative: measured)";
  return ports;
}

// States: x[0..n) the integrals of e, then (filtered derivative only) x[n..2n) the filter states.
class Pid final : public JointController {
 public:
  explicit Pid(const Params& p)
      : JointController(pid_ports(), robot_model_joints(p)),
        measured_(p.string("derivative") == "measured"),
        anti_windup_(p.boolean("anti_windup")) {
    const std::string& d = p.string("derivative");
    if (d != "filtered" && d != "measured")
      p.fail("derivative", "must be 'filtered' or 'measured', not '" + d + "'");
  }

  void setup(const Params& p, std::span<const int> /*in*/) override {
    kp_ = per_joint(p, "kp"), ki_ = per_joint(p, "ki"), kd_ = per_joint(p, "kd");
    nf_ = per_joint(p, "n_filter");
    for (int i = 0; i < n_; ++i) {
      if (!(nf_[i] > 0)) p.fail("n_filter", "must be > 0");
    }
    if (measured_ && !connected_at_finalize(in_qd)) {
      p.fail("derivative", "is 'measured' but input 'qd' is not connected");
    }
    if (p.has("gravity_model")) model_ = load_robot_model(p, "gravity_model", n_);
    set_states(measured_ ? n_ : 2 * n_, 0);
  }

  // Run discrete, the filter state advances by forward Euler, xf += T N (e - xf): its pole 1 - T N lies
  // inside the unit circle only for T N < 2 (and rings below zero from T N > 1).
  void check_period(double period, const Params& p) const override {
    if (measured_) return;
    for (int i = 0; i < n_; ++i) {
      const double tn = period * nf_[i];
      if (tn < 2) continue;
      p.fail("n_filter",
             "is " + format_number(nf_[i]) + " with sample_time " + format_number(period) +
                 ": T N = " + format_number(tn) +
                 " >= 2, and forward Euler makes the derivative filter unstable (its pole 1 - T N = " +
                 format_number(1 - tn) + " is outside the unit circle); use n_filter < 2/T = " +
                 format_number(2 / period) + " (below 1/T = " + format_number(1 / period) +
                 " it does not ring), or a smaller sample_time");
    }
  }

  void outputs(const BlockIo& io) const override {
    const auto ref = io.in(in_ref), q = io.in(in_q), x = io.x();
    auto tau = io.out(0);
    const size_t n = tau.size();
    // Gravity feed-forward g(q) from the controller's model: then the integral need not hold the arm up.
    robot::VectorJ g = robot::VectorJ::Zero(static_cast<Eigen::Index>(n));  // fixed capacity: no heap
    if (model_) g = robot::gravload(*model_, ws_, io.vin(in_q));
    for (size_t i = 0; i < n; ++i) {  // one pass, each torque stored once (see JointController::limit)
      const auto k = static_cast<Eigen::Index>(i);
      const double e =
          q[i] - ref[i];  // docs/CONTROLLERS.md's e = q - q_d; the paper's eq. 20 uses q_d - q and +gains
      const double pid = -(kp_[k] * e + ki_[k] * x[i] + kd_[k] * rate(io, i, e));
      tau[i] = limit(static_cast<int>(i), model_ ? pid + g[k] : pid);
    }
  }

  void derivatives(const BlockIo& io) const override {
    const auto ref = io.in(in_ref), q = io.in(in_q), x = io.x();
    const auto tau = io.out(0);  // the engine runs outputs() at this same point first (Simulink's order)
    auto xdot = io.xdot();
    const size_t n = tau.size();
    for (size_t i = 0; i < n; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double e = q[i] - ref[i];
      // Clamping anti-windup (Simulink's "clamping"): hold the integral of a joint whose output sits on its
      // limit while integrating would push it further out. The integral enters tau as -Ki int e, so it
      // pushes tau up when e < 0.
      bool hold = false;
      if (anti_windup_ && limited()) {
        const double lim = tau_max(static_cast<int>(i)), push = -ki_[k] * e;
        hold = (tau[i] >= lim && push > 0) || (tau[i] <= -lim && push < 0);
      }
      xdot[i] = hold ? 0.0 : e;
      if (!measured_) xdot[n + i] = nf_[k] * (e - x[n + i]);
    }
  }

 private:
  // de/dt: measured (qd - q_d') or through N s/(s + N) with filter state xf, dxf/dt = N (e - xf): then
  // N (e - xf) = [N s/(s + N)] e. The filter starts at 0 like Simulink's, so a step in e at t = 0 gives a
  // derivative kick Kd N e(0) that decays as exp(-N t).
  double rate(const BlockIo& io, size_t i, double e) const {
    if (measured_) return io.in(in_qd)[i] - io.in(in_ref_d)[i];
    return nf_[static_cast<Eigen::Index>(i)] * (e - io.x()[static_cast<size_t>(n_) + i]);
  }

  bool measured_;
  bool anti_windup_;
  Eigen::VectorXd kp_, ki_, kd_, nf_;
  std::shared_ptr<const robot::RobotModel> model_;  // gravity feed-forward (null: none)
  // Scratch for the dynamics call inside const outputs(). A block instance belongs to one Context, and a
  // Context is used by one thread at a time (the engine's rule), so this is never shared between threads.
  mutable robot::Workspace ws_;
};

}  // namespace

BlockInfo pid_info() {
  BlockInfo info{
      .type = "pid",
      .doc = R"(Independent-joint PID (the paper's eq. 19, Figure 3): tau = -(Kp e + Ki int e dt + Kd
          de/dt) with e = q - q_d, the same law as the paper's tau = Kp e' + ... with e' = q_d - q. By
          default de/dt is Simulink's filtered derivative N s/(s + N) applied to e (the filter starts at 0:
          a step in the reference gives a derivative kick Kd N that decays with time constant 1/N);
          derivative: measured uses qd - ref_d instead. With gravity_model the controller adds the gravity
          load g(q) of its own robot model (feed-forward). With tau_max the output is clamped per joint and
          the integral of a saturated joint stops while its error drives it further into the limit
          (clamping anti-windup; anti_windup: false turns it off). Run discrete (sample_time T), the states
          advance by forward Euler; T N >= 2 (an unstable filter) is refused.)",
      .params = {required_param("kp", ParamType::Vector,
                                "proportional gain (N m/rad; one number or one per joint)")
                     .at_least(0),
                 param("ki", ParamType::Vector, "0", "integral gain (N m/(rad s))").at_least(0),
                 param("kd", ParamType::Vector, "0", "derivative gain (N m s/rad)").at_least(0),
                 param("n_filter", ParamType::Vector, "100",
                       "derivative filter coefficient N (rad/s, > 0): Kd N s/(s + N)")
                     .at_least(0),
                 param("derivative", ParamType::String, "filtered",
                       "'filtered' (N s/(s + N) of e; qd and ref_d are not read) or 'measured' (qd - ref_d)"),
                 tau_max_param(),
                 param("anti_windup", ParamType::Bool, "true",
                       "with tau_max: hold the integral of a joint whose torque is saturated while its error "
                       "would push it further into the limit (clamping anti-windup; no effect without "
                       "tau_max). false: the integral always integrates e and may wind up")},
      .sample_time = SampleTime::ContinuousOrDiscrete,
      .example = "{kp: 100, ki: 10, kd: 20, tau_max: 50}",
      .make = factory<Pid>,
  };
  for (auto& spec : robot_model_params("gravity_model",
                                       "robot file for the gravity feed-forward g(q) "
                                       "(optional; default: none)",
                                       /*required=*/false, /*with_rigid=*/false,
                                       RobotModelRole::controller)) {
    info.params.push_back(spec);
  }
  return info;
}

}  // namespace blocksim
