#include "blocks/control/joint_controller.hpp"

#include "blocks/math/broadcast.hpp"

namespace blocksim {

JointController::JointController(const JointPortSet& ports, int fixed_n) : fixed_n_(fixed_n) {
  const int w = fixed_n > 0 ? fixed_n : kInherit;
  in_ref = add_input("ref", w);
  if (ports.ref_d) in_ref_d = add_input("ref_d", w, true, /*optional=*/true);
  if (ports.ref_dd) in_ref_dd = add_input("ref_dd", w, true, /*optional=*/true);
  in_q = add_input("q", w);
  if (ports.qd) in_qd = add_input("qd", w, true, ports.qd_optional);
  add_output("tau", w);
  for (const auto& name : ports.extra_outputs) add_output(name, w);
}

void JointController::finalize(std::span<int> in, std::span<const int> out, const Params& p) {
  n_ = out[0];
  connected_.assign(in.size(), 0);
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] == 0) {
      in[i] = n_;  // optional and unconnected: reads n zeros
      continue;
    }
    connected_[i] = 1;
    if (in[i] != n_) {
      p.fail_block(p.block_prefix() + "input '" + inputs()[i].name + "' has width " + std::to_string(in[i]) +
                   " but the controller drives " + std::to_string(n_) + " joint(s) (every input must be " +
                   std::to_string(n_) + " wide" +
                   (fixed_n_ > 0 ? ", from 'joints')" : ", the widest wired input)"));
    }
  }
  limited_ = p.has("tau_max");
  tau_max_ = per_joint_or(p, "tau_max", std::numeric_limits<double>::infinity());
  for (int i = 0; i < n_; ++i) {
    if (!(tau_max_[i] > 0)) p.fail("tau_max", "must be > 0");
  }
  setup(p, in);
}

Eigen::VectorXd JointController::per_joint(const Params& p, const std::string& name) const {
  return broadcast(p, name, n_, "the number of joints");
}

Eigen::VectorXd JointController::per_joint_or(const Params& p, const std::string& name,
                                              double fallback) const {
  return broadcast_or(p, name, n_, fallback, "the number of joints");
}

ParamSpec tau_max_param() {
  return {.name = "tau_max",
          .type = ParamType::Vector,
          .default_yaml = "",
          .lower = 0,
          .doc = "torque limit |tau| <= tau_max (> 0, N m; one number or one per joint; default: none)"};
}

std::vector<PortDoc> joint_input_docs(const JointPortSet& ports) {
  std::vector<PortDoc> out = {{"ref", "n (joints)", "desired joint positions q_d (rad)"}};
  if (ports.ref_d)
    out.push_back({"ref_d", "n", "desired joint velocities (optional: zeros when unconnected)"});
  if (ports.ref_dd)
    out.push_back({"ref_dd", "n", "desired joint accelerations (optional: zeros when unconnected)"});
  out.push_back({"q", "n", "measured joint positions"});
  if (ports.qd) {
    out.push_back({"qd", "n",
                   ports.qd_optional ? "measured joint velocities (optional)" : "measured joint velocities"});
  }
  return out;
}

}  // namespace blocksim
