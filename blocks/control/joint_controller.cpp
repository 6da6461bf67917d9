#include "blocks/control/joint_controller.hpp"

#include "blocks/math/broadcast.hpp"

namespace blocksim {

JointController::JointController(const JointPortSet& ports, int fixed_n) : fixed_n_(fixed_n) {
  const int w = fixed_n > 0 ? fixed_n : kInherit;
  in_ref = add_input("ref", w, {"desired joint positions q_d (rad)", "n (joints)"});
  if (ports.ref_d) in_ref_d = add_input("ref_d", w, {ports.ref_d_doc, "n"}, true, /*optional=*/true);
  if (ports.ref_dd) {
    in_ref_dd =
        add_input("ref_dd", w, {"desired joint accelerations (optional: zeros when unconnected)", "n"}, true,
                  /*optional=*/true);
  }
  in_q = add_input("q", w, {"measured joint positions", "n"});
  if (ports.qd) in_qd = add_input("qd", w, {ports.qd_doc, "n"}, true, ports.qd_optional);
  add_output("tau", w, {"joint torques (N m), clamped to tau_max", "n"});
  for (const auto& [name, doc] : ports.extra_outputs) add_output(name, w, {doc, "n"});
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
      p.fail_block(p.block_prefix() + "input '" + input_ports()[i].name + "' has width " +
                   std::to_string(in[i]) + " but the controller drives " + std::to_string(n_) +
                   " joint(s) (every input must be " + std::to_string(n_) + " wide" +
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
  return param("tau_max", ParamType::Vector, "",
               "torque limit |tau| <= tau_max (> 0, N m; one number or one per joint; default: none)")
      .at_least(0);
}

}  // namespace blocksim
