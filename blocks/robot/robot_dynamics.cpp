// robot_dynamics: the plant. States q, q̇ of an n-joint chain; q̈ = M(q)⁻¹ (τ_applied + τ_dist − C(q,q̇)q̇ − g(q)
// − F(q̇)), τ_applied = clamp(τ, −τ_max, τ_max) by the robot file's drive limits (none with ideal: true);
// q_enc is q as the encoders report it. Under a solver that locates events, each drive's friction sticks and
// slips by the modes of blocks/discontinuities/stick_slip.hpp (see derivatives() and event()).
#include "blocks/framework/registry.hpp"
#include "codegen/generated_models.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

#include "blocks/discontinuities/stick_slip.hpp"
#include "blocks/robot/robot_model_param.hpp"
#include "robot/robot.hpp"

namespace blocksim {

namespace {

namespace ss = stick_slip;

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
    // Stick/slip needs friction to stick with; on the link side a drive holds its joint while the torque
    // that would move it lies in [|G| tc_neg, |G| tc_pos] (robot::friction's Coulomb levels, no separate
    // static level in the robot file).
    stick_ = p.boolean("friction") && p.boolean("stick_slip");
    for (int i = 0; i < n; ++i) {
      const robot::JointFrame& j = model_ptr_->jf[static_cast<size_t>(i)];
      limits_[static_cast<size_t>(i)] = {j.tc_neg_link, j.tc_pos_link};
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

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& /*p*/) override {
    in[1] = n_;
    if (!stick_) return;
    set_modes(n_);
    std::vector<Crossing> dirs;
    for (int i = 0; i < n_; ++i)
      dirs.insert(dirs.end(), std::begin(ss::kDirections), std::end(ss::kDirections));
    set_zero_crossings(std::move(dirs));
  }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    for (int i = 0; i < n_; ++i) x[static_cast<size_t>(i)] = q0_(i), x[static_cast<size_t>(n_ + i)] = qd0_(i);
    for (double& m : io.mode()) m = ss::kUndecided;
  }

  // The first major step, with every input known: each joint at rest (qd exactly 0) is a candidate to
  // stick, the others slip with their rate; settle() decides which candidates friction can hold together.
  // The outputs do not read the modes, so none changes here.
  bool start(const BlockIo& io) const override {
    if (!stick_ || !io.locates_events) return false;
    Modes mode;
    current_modes(io, mode);
    for (int i = 0; i < n_; ++i) io.mode()[static_cast<size_t>(i)] = mode[static_cast<size_t>(i)];
    return false;
  }

  // q_enc and tau_applied only when something reads them: this runs at every solver stage, where a closed
  // loop on exact angles reads neither, and a sampled controller on the encoders reads q_enc only at its
  // hits. q and qd in loops of their own, which the compiler turns into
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
    if (stick_ && io.locates_events) return held_derivatives(io);
    const double* x = io.x().data();
    const Eigen::Map<const Eigen::VectorXd> q(x, n_), qd(x + n_, n_);
    robot::VectorJ tau;
    applied(io, tau);
    const bool ok = robot::fdyn(*model_ptr_, ws_, q, qd, tau, qdd_, io.dynamics_memo());
    if (!ok) io.fault("the mass matrix is not positive definite");
    auto xdot = io.xdot();
    for (int i = 0; i < n_; ++i) {
      xdot[static_cast<size_t>(i)] = qd(i);
      // A mass matrix that is not positive definite has no forward dynamics: NaN makes the simulator stop,
      // and the fault above gives it the reason.
      xdot[static_cast<size_t>(n_ + i)] = ok ? qdd_(i) : std::numeric_limits<double>::quiet_NaN();
    }
  }

  // Exact partials for bdf and adams: robot::fdyn_jacobian, the generic kernels over dual numbers (the
  // derivatives of the generated code derivatives() runs, to rounding). Not with stick-slip: which joints are
  // held is a mode, and each choice is another system. A saturated drive passes no change of its command
  // (the limit's side at the limit itself); the encoders' rounding is piecewise constant, and without
  // encoders q_enc is q. Coulomb friction: the derivative of the branch taken (robot/dynamics_jacobian.hpp).
  bool provides_partials() const override { return !stick_; }
  void partials(const BlockIo& io, Partials& d) const override {
    const double* x = io.x().data();
    const Eigen::Map<const Eigen::VectorXd> q(x, n_), qd(x + n_, n_);
    robot::VectorJ tau, qdd;
    applied(io, tau);
    robot::MatrixJ dq, dqd, dtau;
    if (!robot::fdyn_jacobian(*model_ptr_, q, qd, tau, qdd, dq, dqd, dtau)) return;  // derivatives() faults
    const auto n = static_cast<Eigen::Index>(n_);
    d.dy_dx(0).leftCols(n).setIdentity();
    d.dy_dx(1).rightCols(n).setIdentity();
    auto dq_enc = d.dy_dx(2);
    auto dxdot = d.dxdot_dx();
    dxdot.topRightCorner(n, n).setIdentity();
    dxdot.bottomLeftCorner(n, n) = dq;
    dxdot.bottomRightCorner(n, n) = dqd;
    const auto cmd = io.in(0);
    auto dapplied = d.dy_du(3, 0);
    auto dxdot_dcmd = d.dxdot_du(0), dxdot_ddist = d.dxdot_du(1);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(resolution_(i) > 0)) dq_enc(i, i) = 1;
      const double pass = std::abs(cmd[static_cast<size_t>(i)]) < tau_max_(i) ? 1.0 : 0.0;
      dapplied(i, i) = pass;
      dxdot_dcmd.bottomRows(n).col(i) = pass * dtau.col(i);
      if (dxdot_ddist.cols() == n) dxdot_ddist.bottomRows(n).col(i) = dtau.col(i);  // when tau_dist is wired
    }
  }

  // Per joint: the rate reaching zero while slipping positive (falling) or negative (rising), and, stuck,
  // how far the holding torque is past the drive's limit (rising: break away), in stick_slip's order.
  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    if (!stick_) return;
    if (!io.locates_events) {  // no modes under a fixed-step solver: constants that never cross (idle at 0)
      std::fill(g.begin(), g.end(), 0.0);
      return;
    }
    const double* qd = io.x().data() + n_;
    Modes mode;
    current_modes(io, mode);
    robot::VectorJ hold = robot::VectorJ::Zero(n_);
    if (any_stuck(mode)) {
      robot::VectorJ tau, qdd;
      applied(io, tau);
      if (!held_dynamics(io.x().data(), tau, mode, qdd, hold))
        hold.setConstant(std::numeric_limits<double>::quiet_NaN());  // derivatives() reports the fault
    }
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<size_t>(i);
      ss::surfaces(true, mode[k], qd[i], hold(i), limits_[k], &g[3 * k], ss::Idle::AtZero);
    }
  }

  // A joint whose rate reached zero is at rest: friction holds it if it can. A stuck joint whose holding
  // torque reached its limit breaks away in the direction of that torque. Which of the joints at rest stay
  // held is decided together (settle()), and each one held gets a rate of exactly 0, so that its angle stays
  // where the event put it, to the bit, until it breaks away.
  bool event(const BlockIo& io, Fired fired) const override {
    if (!stick_ || !io.locates_events) return false;
    Modes mode;
    current_modes(io, mode);
    robot::VectorJ tau, qdd, hold = robot::VectorJ::Zero(n_);
    applied(io, tau);
    if (any_stuck(mode) && !held_dynamics(io.x().data(), tau, mode, qdd, hold)) return false;
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<size_t>(i);
      const ss::Change c = ss::change(mode[k], fired, 3 * k);
      // A joint that stopped is at rest: a candidate to stick, decided with the others below.
      if (c == ss::Change::Stopped) mode[k] = ss::kStuck;
      if (c == ss::Change::BrokeAway) mode[k] = ss::after(c, mode[k], hold(i), limits_[k]);
    }
    settle(io.x().data(), tau, mode);
    bool changed = false;
    auto x = io.x_mut();
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<size_t>(i);
      io.mode()[k] = mode[k];
      if (mode[k] == ss::kStuck && x[static_cast<size_t>(n_ + i)] != 0)
        x[static_cast<size_t>(n_ + i)] = 0, changed = true;
    }
    return changed;
  }

 private:
  using Modes = std::array<double, robot::kMaxJoints>;

  // The torque the drives apply plus the disturbance: the drives saturate the command; the disturbance is
  // external and is not limited.
  void applied(const BlockIo& io, robot::VectorJ& tau) const {
    if (limited_) {
      tau.resize(n_);
      const auto cmd = io.in(0), dist = io.in(1);
      for (int i = 0; i < n_; ++i)
        tau(i) = drive(cmd[static_cast<size_t>(i)], i) + dist[static_cast<size_t>(i)];
    } else {
      tau = io.vin(0) + io.vin(1);
    }
  }

  bool any_stuck(const Modes& mode) const {
    for (int i = 0; i < n_; ++i)
      if (mode[static_cast<size_t>(i)] == ss::kStuck) return true;
    return false;
  }

  // The Coulomb torque of joint i (link side, on the left of M qdd + h + F = tau) for its slip mode.
  double coulomb(int i, double mode) const {
    const ss::Limits& l = limits_[static_cast<size_t>(i)];
    return mode == ss::kSlipPositive ? l.hi : mode == ss::kSlipNegative ? l.lo : 0.0;
  }

  // The modes held, with any not decided yet (before the first major step: a harness, a stage before
  // start()) decided as start() would, without storing them.
  void current_modes(const BlockIo& io, Modes& mode) const {
    const auto m = io.mode();
    bool undecided = false;
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<size_t>(i);
      mode[k] = m[k];
      undecided = undecided || m[k] == ss::kUndecided;
    }
    if (!undecided) return;
    const double* qd = io.x().data() + n_;
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<size_t>(i);
      if (mode[k] != ss::kUndecided) continue;
      mode[k] = ss::resting(ss::kUndecided, qd[i], 0.0) ? ss::kStuck
                : qd[i] > 0                             ? ss::kSlipPositive
                                                        : ss::kSlipNegative;
    }
    robot::VectorJ tau;
    applied(io, tau);
    settle(io.x().data(), tau, mode);
  }

  // Which of the joints marked stuck friction can hold together. Their holding torques are coupled through
  // M (a joint held is a constraint on the others' accelerations, and each free joint's acceleration loads
  // the held ones), so releasing one changes what the others must hold. Releasing every joint past its
  // limit at once could release one that holds once the worst has gone; so the joint furthest past its
  // limit is released (slipping in the direction of its holding torque, stick_slip::at_rest) and the rest
  // are decided again, until every joint left stuck holds. At most n rounds; for one joint this is
  // stick_slip::at_rest.
  void settle(const double* x, const robot::VectorJ& tau, Modes& mode) const {
    robot::VectorJ qdd, hold;
    for (int round = 0; round < n_ && any_stuck(mode); ++round) {
      if (!held_dynamics(x, tau, mode, qdd, hold)) return;  // derivatives() reports the fault
      int worst = -1;
      double worst_excess = 0;
      for (int i = 0; i < n_; ++i) {
        const auto k = static_cast<size_t>(i);
        if (mode[k] != ss::kStuck) continue;
        const double e = ss::excess(hold(i), limits_[k]);
        if (e > worst_excess) worst = i, worst_excess = e;
      }
      if (worst < 0) return;
      const auto w = static_cast<size_t>(worst);
      mode[w] = ss::at_rest(hold(worst), limits_[w]);
    }
  }

  // The dynamics with the stuck joints held: qdd (0 for a stuck joint) and, in hold, the torque friction
  // exerts to hold each stuck joint (0 for the others). With M qdd + h + F = tau, q and qd split into free
  // joints F and stuck joints S (qd_S is 0): M_FF qdd_F = (tau - h - F)_F, with h = C qd + g and F the
  // viscous and mode-given Coulomb friction of the free joints, and hold_S = (tau - h)_S - M_SF qdd_F.
  // With nothing stuck it is the generated fdyn (its Coulomb term follows the sign of qd; tau is corrected
  // where the slip mode says otherwise, as inside the step that locates a stop), so the plant keeps its fast
  // path while every joint moves (solving with the controller's factors in `memo`, the run's, when they
  // are this model's at this state). Returns false when M is not positive definite.
  bool held_dynamics(const double* x, const robot::VectorJ& tau, const Modes& mode, robot::VectorJ& qdd,
                     robot::VectorJ& hold, robot::FactorsMemo* memo = nullptr) const {
    const int n = n_;
    const Eigen::Map<const Eigen::VectorXd> q(x, n);
    robot::VectorJ qd = Eigen::Map<const Eigen::VectorXd>(x + n, n);
    hold.setZero(n);
    if (!any_stuck(mode)) {
      robot::VectorJ t = tau;
      for (int i = 0; i < n; ++i) {
        const double by_sign = qd(i) > 0   ? coulomb(i, ss::kSlipPositive)
                               : qd(i) < 0 ? coulomb(i, ss::kSlipNegative)
                                           : 0.0;
        const double by_mode = coulomb(i, mode[static_cast<size_t>(i)]);
        if (by_sign != by_mode) t(i) += by_sign - by_mode;
      }
      return robot::fdyn(*model_ptr_, ws_, q, qd, t, qdd, memo);
    }
    std::array<int, robot::kMaxJoints> free{};
    int nf = 0;
    for (int i = 0; i < n; ++i) {
      if (mode[static_cast<size_t>(i)] == ss::kStuck)
        qd(i) = 0;
      else
        free[static_cast<size_t>(nf++)] = i;
    }
    const robot::MatrixJ M = robot::inertia(*model_ptr_, ws_, q);
    const robot::VectorJ h = robot::nonlinear(*model_ptr_, ws_, q, qd);
    robot::VectorJ r(n);
    for (int i = 0; i < n; ++i) {
      const double m = mode[static_cast<size_t>(i)];
      r(i) = tau(i) - h(i) -
             (m == ss::kStuck ? 0.0 : model_ptr_->jf[static_cast<size_t>(i)].b_link * qd(i) + coulomb(i, m));
    }
    // M_FF qdd_F = r_F by Cholesky (M_FF is a principal submatrix of M: positive definite when M is).
    robot::MatrixJ L(nf, nf);
    robot::VectorJ y(nf);
    for (int a = 0; a < nf; ++a) {
      y(a) = r(free[static_cast<size_t>(a)]);
      for (int b = 0; b < nf; ++b) L(a, b) = M(free[static_cast<size_t>(a)], free[static_cast<size_t>(b)]);
    }
    for (int j = 0; j < nf; ++j) {
      double d = L(j, j);
      for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
      if (!(d > 0)) return false;
      L(j, j) = std::sqrt(d);
      for (int i = j + 1; i < nf; ++i) {
        double s = L(i, j);
        for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
        L(i, j) = s / L(j, j);
      }
    }
    for (int i = 0; i < nf; ++i) {
      for (int k = 0; k < i; ++k) y(i) -= L(i, k) * y(k);
      y(i) /= L(i, i);
    }
    for (int i = nf - 1; i >= 0; --i) {
      for (int k = i + 1; k < nf; ++k) y(i) -= L(k, i) * y(k);
      y(i) /= L(i, i);
    }
    qdd.setZero(n);
    for (int a = 0; a < nf; ++a) qdd(free[static_cast<size_t>(a)]) = y(a);
    for (int s = 0; s < n; ++s) {
      if (mode[static_cast<size_t>(s)] != ss::kStuck) continue;
      double v = r(s);
      for (int a = 0; a < nf; ++a) v -= M(s, free[static_cast<size_t>(a)]) * y(a);
      hold(s) = v;
    }
    return true;
  }

  // derivatives() under a solver that locates events: a stuck joint neither moves nor accelerates (both of
  // its derivatives exactly 0, so every solver keeps its q and qd to the bit); the others follow
  // held_dynamics().
  void held_derivatives(const BlockIo& io) const {
    Modes mode;
    current_modes(io, mode);
    robot::VectorJ tau, hold;
    applied(io, tau);
    const bool ok = held_dynamics(io.x().data(), tau, mode, qdd_, hold, io.dynamics_memo());
    if (!ok) io.fault("the mass matrix is not positive definite");
    const double* x = io.x().data();
    auto xdot = io.xdot();
    for (int i = 0; i < n_; ++i) {
      const bool stuck = mode[static_cast<size_t>(i)] == ss::kStuck;
      xdot[static_cast<size_t>(i)] = stuck ? 0.0 : x[n_ + i];
      xdot[static_cast<size_t>(n_ + i)] = !ok     ? std::numeric_limits<double>::quiet_NaN()
                                          : stuck ? 0.0
                                                  : qdd_(i);
    }
  }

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
  bool stick_ = false;         // friction sticks by modes under a solver that locates events
  std::array<ss::Limits, robot::kMaxJoints> limits_{};  // per joint: the torques friction holds, link side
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
          loop is no algebraic loop. A mass matrix that is not positive definite stops the run. Drive
          friction F = G^2 B q' + |G| Tc(sign q'), Tc+ for q' > 0 and Tc- for q' < 0. Under euler and rk4 it is
          that at every evaluation. Under dopri5, bdf and adams (stick_slip: true) each joint slips or sticks by
          located events: a joint whose rate reaches 0 sticks when the torque that would move it lies in
          [|G| Tc-, |G| Tc+] and its rate is set to exactly 0, so its angle stays put to the bit (otherwise it
          slips the other way); while stuck q'' = 0 and the friction is the torque that holds it, solved
          together for all stuck joints, and its reaching the limit breaks the joint away in its direction.
          Joints that stop together are decided together (the one furthest past its limit is released first,
          then the others again); a joint starting at rest is decided at t = 0. Surfaces of joint i (0-based,
          as --events names them): 3i its rate falling to 0 while slipping +, 3i+1 rising to 0 while slipping
          -, 3i+2 its holding torque reaching the limit while stuck. stick_slip: false keeps the sign formula
          under every solver (dopri5 then chatters near q' = 0). Without stick-slip (stick_slip: false, or
          friction: false) bdf and adams get the block's exact partials (the generic dynamics over dual
          numbers); with it, CVODE's difference quotients.)",
      .params = robot_model_params("model", "the robot", /*required=*/true, /*with_rigid=*/false,
                                   RobotModelRole::plant),
      .sample_time = SampleTime::Continuous,
      .example = "{model: puma560, joints: 3, payload: 1}",
      .make = factory<RobotDynamics>,
  };
  info.params.push_back(param("q0", ParamType::Vector, "0", "initial joint angles (rad)"));
  info.params.push_back(param("qd0", ParamType::Vector, "0", "initial joint rates (rad/s)"));
  info.params.push_back(param("friction", ParamType::Bool, "true", "include drive friction"));
  info.params.push_back(
      param("stick_slip", ParamType::Bool, "true",
            "under dopri5, bdf and adams: a joint whose rate reaches 0 sticks while its drive's "
            "Coulomb friction can hold it (located events); false: friction by the sign of "
            "the rate under every solver"));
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
