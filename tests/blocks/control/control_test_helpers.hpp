#pragma once
// Shared by the controller tests: small robot files with hand-checkable dynamics, and a closed loop of one
// controller block (driven by BlockHarness) around a robot plant M q'' + C qd + g + F = tau + dist, both
// integrated together by classic RK4 at a fixed step.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "robot/robot.hpp"
#include "tests/support/block_harness.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {

// A PID block (pid or pid_controller) in a loop with the first-order plant y' = -a y + g u, u its first output,
// the plant and the controller's states integrated together by classic RK4 at step h. The block reads the
// setpoint r at input `setpoint` and y at input `measurement`; after each step u is the output at the new
// point, for the tests that compare it.
struct PidFirstOrderLoop {
  BlockHarness pid;
  int setpoint, measurement;
  double a, g, y = 0, t = 0, u = 0;
  PidFirstOrderLoop(const std::string& type, const std::string& params, std::vector<int> input_widths,
                    int setpoint_, int measurement_, double a_, double g_)
      : pid(make_block(type, params), std::move(input_widths)),
        setpoint(setpoint_),
        measurement(measurement_),
        a(a_),
        g(g_) {}

  // dy/dt and the controller's state derivatives at (te, ye, x) for the setpoint r.
  double eval(double te, double ye, const std::vector<double>& x, double r, std::vector<double>& xdot) {
    pid.set_input(setpoint, {r});
    pid.set_input(measurement, {ye});
    pid.x() = x;
    const double ue = pid.outputs(te)[0];
    xdot = pid.derivatives(te);
    return -a * ye + g * ue;
  }
  void step(double h, double r) {
    const std::vector<double> x0 = pid.x();
    std::vector<double> k1, k2, k3, k4, xs(x0.size());
    const double d1 = eval(t, y, x0, r, k1);
    for (size_t i = 0; i < xs.size(); ++i) xs[i] = x0[i] + 0.5 * h * k1[i];
    const double d2 = eval(t + h / 2, y + h / 2 * d1, xs, r, k2);
    for (size_t i = 0; i < xs.size(); ++i) xs[i] = x0[i] + 0.5 * h * k2[i];
    const double d3 = eval(t + h / 2, y + h / 2 * d2, xs, r, k3);
    for (size_t i = 0; i < xs.size(); ++i) xs[i] = x0[i] + h * k3[i];
    const double d4 = eval(t + h, y + h * d3, xs, r, k4);
    y += h / 6 * (d1 + 2 * d2 + 2 * d3 + d4);
    for (size_t i = 0; i < xs.size(); ++i) xs[i] = x0[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    t += h;
    pid.x() = xs;
    pid.set_input(setpoint, {r});
    pid.set_input(measurement, {y});
    u = pid.outputs(t)[0];
  }
};

// One link of length 0.5 m turning about the base z axis, gravity along -y of the base: a pendulum in the
// x-y plane. By hand (standard DH, frame 1 at the link's far end, com 0.25 m from the joint):
//   M = Izz + m r^2 + G^2 Jm = 0.05 + 2 * 0.25^2 + 10^2 * 1e-3 = 0.275 kg m^2 (constant),
//   g(q) = m g0 r cos q = 2 * 9.81 * 0.25 cos q = 4.905 cos q N m,
//   F(qd) = G^2 B qd + |G| Tc sign(qd) = 0.1 qd + 0.5 sign(qd) N m.
inline constexpr double kOneLinkInertia = 0.275;
inline constexpr double kOneLinkGravity = 4.905;
inline const char* kOneLinkYaml = R"(name: one_link
convention: standard
gravity: [0, -9.81, 0]
links:
  - {a: 0.5, alpha: 0, d: 0, mass: 2, com: [-0.25, 0, 0], inertia: [0.05, 0.05, 0.05, 0, 0, 0],
     Jm: 1.0e-3, G: 10, B: 1.0e-3, Tc: [0.05, -0.05]}
)";

inline std::string puma560_path() {
  return std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";
}

// The PUMA 560's first three joints, wrist locked at zero: the paper's study case (the plant here).
inline const robot::RobotModel& puma3() {
  static const robot::RobotModel m =
      robot::reduced(robot::load_robot(puma560_path()), 3, robot::VectorJ::Zero(3));
  return m;
}

class ArmLoop {
 public:
  // Wires every input the controller has: ref, ref_d, ref_dd (zeros unless reference() sets them), q, qd.
  ArmLoop(MadeBlock controller, const robot::RobotModel& plant) : plant_(plant), n_(plant.n) {
    std::vector<int> widths;
    for (const auto& in : controller->input_ports()) {
      widths.push_back(n_);
      port_[in.name] = static_cast<int>(widths.size()) - 1;
    }
    ctrl_ = std::make_unique<BlockHarness>(std::move(controller), widths);
    ref = ref_d = ref_dd = dist = q = qd = robot::VectorJ::Zero(n_);
    xc = ctrl_->x();  // the block's initial states
  }

  BlockHarness& controller() { return *ctrl_; }

  robot::VectorJ ref, ref_d, ref_dd;  // the reference; reference(t, *this) may change it
  robot::VectorJ dist;                // torque disturbance on the plant, not seen by the controller
  std::function<void(double, ArmLoop&)> reference;
  double t = 0;
  robot::VectorJ q, qd;
  std::vector<double> xc;  // controller states

  // Controller output `o` at the current time and state.
  std::vector<double> output(int o = 0) {
    robot::VectorJ qdd;
    std::vector<double> xdot;
    eval(t, q, qd, xc, qdd, xdot);
    return ctrl_->output(o);
  }

  void step(double h) {
    const size_t nx = xc.size();
    robot::VectorJ a1, a2, a3, a4;
    std::vector<double> x1(nx), k1, k2, k3, k4;
    const robot::VectorJ q0 = q, v0 = qd;
    eval(t, q0, v0, xc, a1, k1);
    const robot::VectorJ v1 = v0;
    const robot::VectorJ q2 = q0 + 0.5 * h * v1, v2 = v0 + 0.5 * h * a1;
    for (size_t i = 0; i < nx; ++i) x1[i] = xc[i] + 0.5 * h * k1[i];
    eval(t + 0.5 * h, q2, v2, x1, a2, k2);
    const robot::VectorJ q3 = q0 + 0.5 * h * v2, v3 = v0 + 0.5 * h * a2;
    for (size_t i = 0; i < nx; ++i) x1[i] = xc[i] + 0.5 * h * k2[i];
    eval(t + 0.5 * h, q3, v3, x1, a3, k3);
    const robot::VectorJ q4 = q0 + h * v3, v4 = v0 + h * a3;
    for (size_t i = 0; i < nx; ++i) x1[i] = xc[i] + h * k3[i];
    eval(t + h, q4, v4, x1, a4, k4);
    q = q0 + h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    qd = v0 + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    for (size_t i = 0; i < nx; ++i) xc[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    t += h;
  }

  // Block::start at the current time, as the simulator calls it at t = 0 (after the inputs are set).
  bool start() {
    robot::VectorJ qdd;
    std::vector<double> xdot;
    eval(t, q, qd, xc, qdd, xdot);
    const bool changed = ctrl_->start(t);
    xc = ctrl_->x();
    return changed;
  }

  // Runs to time t_end in steps of h, calling `each` after every step.
  void run(double t_end, double h, const std::function<void(ArmLoop&)>& each = {}) {
    while (t < t_end - 0.5 * h) {
      step(h);
      if (each) each(*this);
    }
  }

 private:
  static std::vector<double> vec(const robot::VectorJ& v) { return {v.data(), v.data() + v.size()}; }
  void set(const char* port, const robot::VectorJ& v) {
    auto it = port_.find(port);
    if (it != port_.end()) ctrl_->set_input(it->second, vec(v));
  }
  void eval(double te, const robot::VectorJ& qe, const robot::VectorJ& qde, const std::vector<double>& x,
            robot::VectorJ& qdd, std::vector<double>& xdot) {
    if (reference) reference(te, *this);
    set("ref", ref), set("ref_d", ref_d), set("ref_dd", ref_dd), set("q", qe), set("qd", qde);
    ctrl_->x() = x;
    ctrl_->outputs(te);
    xdot = ctrl_->derivatives(te);
    const auto& tau = ctrl_->output(0);
    robot::VectorJ total = dist;
    for (int i = 0; i < n_; ++i) total[i] += tau[static_cast<size_t>(i)];
    if (!robot::fdyn(plant_, ws_, qe, qde, total, qdd)) throw std::runtime_error("fdyn failed");
  }

  const robot::RobotModel& plant_;
  int n_;
  std::map<std::string, int> port_;
  std::unique_ptr<BlockHarness> ctrl_;
  robot::Workspace ws_;
};

}  // namespace blocksim::testing
