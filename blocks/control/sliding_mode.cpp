#include "blocks/control/sliding_mode.hpp"

#include "blocks/control/model_based.hpp"
#include "blocks/robot/robot_model_param.hpp"

namespace blocksim {

namespace {

// The output s exists only when asked for (output_s: true): a block with one output can be wired as
// `ctrl -> plant.tau`, and diagrams that do not scope s get no "not connected" warning.
JointPortSet sliding_ports(bool output_s) {
  JointPortSet ports;
  if (output_s) ports.extra_outputs = {{"s", "the sliding variable (rad/s; only with output_s: true)"}};
  return ports;
}

// Equation numbers are the paper's (section 4.2). Its X is our q, its mu our Lambda (lambda), its
// e = X - X_d (eq. 23) our e = q - q_d. The printed equations have typos; what is implemented is the standard
// form (Slotine & Li, Applied Nonlinear Control, ch. 7), as docs/CONTROLLERS.md states:
//   eq. 27 prints S dS/dt <= eta |S|: the reaching condition is S dS/dt <= -eta |S|.
//   eq. 40 prints (Xd - Xd_d) + 2 mu (Xd - Xd_d) + mu^2 (X - X_d) for (d/dt + mu)^2 int e: it is
//          de + 2 mu e + mu^2 int e dt.
//   eq. 41 prints + mu^2 (X - X_d): making dS/dt = 0 of eq. 40 needs - mu^2 e.
//   eq. 43 prints tau_eq = [A^-1 (B + C + G) + dS/dt] A: the equivalent control is the model's inverse
//          dynamics at the acceleration of eq. 36/41, tau_eq = M^ v + C^ qd + g^ (M^ = A, C^ qd = B + C, g^ =
//          G).
//   eqs. 44-46 print tau_dis = +K S_sign: with e = q - q_d it must be -K sign(s) (eq. 37 and eq. 39 have
//          the minus sign), else s is pushed away from the surface.
//   eq. 47 prints S = mu e + de + (1/2)^2 int e, which is not eq. 40's surface; ismc uses eq. 40.
class SlidingMode final : public ModelBasedController {
 public:
  SlidingMode(const Params& p, Surface surface)
      : ModelBasedController(p, sliding_ports(p.boolean("output_s"))),
        surface_(surface),
        output_s_(p.boolean("output_s")),
        on_surface_(surface == Surface::Integral && p.boolean("start_on_surface")),
        anti_windup_(surface == Surface::Integral && p.boolean("anti_windup")) {}

  void setup(const Params& p, std::span<const int> /*in*/) override {
    lambda_ = per_joint(p, "lambda"), k_ = per_joint(p, "k"), phi_ = per_joint(p, "phi");
    for (int i = 0; i < n_; ++i) {
      if (!(lambda_[i] > 0)) p.fail("lambda", "must be > 0 (the surface's slope)");
    }
    load_model(p);
    set_states(surface_ == Surface::Integral ? n_ : 0, 0);  // ismc: x = int e dt, from 0
  }

  // Per joint, as plain loops: this runs at every solver stage of a closed loop.
  void outputs(const BlockIo& io) const override {
    const auto q = io.in(in_q), qd = io.in(in_qd), ref = io.in(in_ref), ref_d = io.in(in_ref_d),
               ref_dd = io.in(in_ref_dd);
    const bool integral = surface_ == Surface::Integral;
    const auto x = io.x();
    robot::VectorJ s(n_), v(n_);
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<size_t>(i);
      const double L = lambda_[i];
      const double e = q[k] - ref[k];      // eq. 23
      const double de = qd[k] - ref_d[k];  // eq. 30
      if (integral) {
        s[i] = de + 2 * L * e + L * L * x[k];       // eq. 40 (cleaned)
        v[i] = ref_dd[k] - 2 * L * de - L * L * e;  // eq. 41 (sign fixed)
      } else {
        s[i] = de + L * e;          // eq. 29 / 31
        v[i] = ref_dd[k] - L * de;  // eq. 36: makes ds/dt = 0 on the model
      }
    }
    const robot::VectorJ tau =
        inverse_dynamics(io, v);  // eq. 43 (cleaned): tau_eq = M^ v + C^ qd + g^ (+ F^)
    const auto out = io.out(0);
    for (int i = 0; i < n_; ++i)  // eqs. 37-38, 45 (sign fixed), within tau_max
      out[static_cast<size_t>(i)] = limit(i, tau[i] - k_[i] * switching(s[i], phi_[i]));
    if (output_s_) io.vout(1) = s;
  }

  // Utkin's integral sliding mode: the integral starts at -(de + 2 Lambda e) / Lambda^2, so s(0) = 0 and
  // there is no reaching phase. With an exact model the error then follows e'' + 2 Lambda e' + Lambda^2 e = 0
  // from t = 0: (e0 + (de0 + Lambda e0) t) exp(-Lambda t), which for a step (de0 = 0) never overshoots. From
  // 0 instead, s(0) = 2 Lambda e0 is reached first, with the integral wound up on the way, and the response
  // overshoots to unwind it.
  bool start(const BlockIo& io) const override {
    if (!on_surface_) return false;
    const auto q = io.vin(in_q), qd = io.vin(in_qd);
    const robot::VectorJ e = q - io.vin(in_ref), de = qd - io.vin(in_ref_d);
    auto x = io.x_mut();
    for (int i = 0; i < n_; ++i)
      x[static_cast<size_t>(i)] = -(de[i] + 2 * lambda_[i] * e[i]) / (lambda_[i] * lambda_[i]);
    return true;
  }

  // ismc: d/dt int e = e, with clamping anti-windup under tau_max (the rule of pid, Simulink's "clamping"):
  // the integral x_i enters only tau_i, through -K_i sw(s_i) with s_i = ... + Lambda_i^2 x_i and sw
  // non-decreasing, so d tau_i / d x_i = -K_i Lambda_i^2 sw'(s_i) <= 0: integrating e_i pushes tau_i in the
  // direction of -e_i. A joint whose output sits on +tau_max holds its integral while e_i < 0 (that would
  // raise tau_i further), one on -tau_max while e_i > 0. The M^ Lambda^2 e term is not the integral and is
  // not touched. Per joint: x_i affects no other joint's torque.
  void derivatives(const BlockIo& io) const override {
    if (surface_ != Surface::Integral) return;
    const auto q = io.in(in_q), ref = io.in(in_ref);
    const auto tau = io.out(0);  // the engine runs outputs() at this same point first (Simulink's order)
    auto xdot = io.xdot();
    for (size_t i = 0; i < xdot.size(); ++i) {
      const double e = q[i] - ref[i];
      bool hold = false;
      if (anti_windup_ && limited()) {
        const double lim = tau_max(static_cast<int>(i)), push = -e;
        hold = (tau[i] >= lim && push > 0) || (tau[i] <= -lim && push < 0);
      }
      xdot[i] = hold ? 0.0 : e;
    }
  }

 private:
  Surface surface_;
  bool output_s_;
  bool on_surface_;   // ismc with start_on_surface
  bool anti_windup_;  // ismc with anti_windup (acts only with tau_max)
  robot::VectorJ lambda_, k_, phi_;
};

}  // namespace

std::unique_ptr<Block> make_sliding_mode(const Params& p, Surface surface) {
  return std::make_unique<SlidingMode>(p, surface);
}

std::vector<ParamSpec> sliding_mode_params() {
  std::vector<ParamSpec> out = robot_model_params("model", "the controller's robot model", /*required=*/true,
                                                  /*with_rigid=*/true, RobotModelRole::controller);
  out.push_back(
      required_param(
          "lambda", ParamType::Vector,
          "surface slope Lambda (1/s, > 0; the paper's mu): on the surface e decays as exp(-Lambda t)")
          .at_least(0));
  out.push_back(
      required_param("k", ParamType::Vector,
                     "switching gain K (N m, >= 0): must exceed the model error to reach the surface")
          .at_least(0));
  out.push_back(param("phi", ParamType::Vector, "0",
                      "boundary layer (>= 0): 0 switches with sign(s) (chatters), > 0 uses sat(s/phi)")
                    .at_least(0));
  out.push_back(tau_max_param());
  out.push_back(param("output_s", ParamType::Bool, "false",
                      "add the output s (the sliding variable, for scopes and tests)"));
  return out;
}

}  // namespace blocksim
