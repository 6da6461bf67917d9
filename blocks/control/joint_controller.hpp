#pragma once
// What every joint controller of blocks/control shares: the ports (ref, ref_d, ref_dd, q, qd -> tau, and
// extra outputs), the joint count n taken from what is wired, per-joint gains that may be written as one
// number, and the optional torque limit tau_max.
#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "blocks/framework/block.hpp"
#include "blocks/framework/params.hpp"
#include "blocks/framework/registry.hpp"

namespace blocksim {

// Which of the common inputs a controller has, and which of them may stay unconnected (they read zeros).
struct JointPortSet {
  bool ref_d = true, ref_dd = true;  // always optional
  bool qd = true;
  bool qd_optional = false;
  // The docs of ref_d and qd (pid reads them only with derivative: measured).
  std::string ref_d_doc = "desired joint velocities (optional: zeros when unconnected)";
  std::string qd_doc = "measured joint velocities";
  std::vector<std::pair<std::string, std::string>> extra_outputs;  // after tau, each n wide: name, doc
};

class JointController : public Block {
 public:
  // Port indices; -1 where the block has no such input.
  int in_ref = -1, in_ref_d = -1, in_ref_dd = -1, in_q = -1, in_qd = -1;

  // Widths: every input and output is n wide. n is fixed by `fixed_n` (> 0, from a parameter) or inferred
  // from the widest wired input; finalize() names any input whose width differs.
  void finalize(std::span<int> in, std::span<const int> out, const Params& p) final;

 protected:
  JointController(const JointPortSet& ports, int fixed_n);

  // Called by finalize() once n is known, with the block's parameters and the widths of the inputs (0:
  // optional and unconnected). Check parameters against n, load models, size members and set_states() here.
  virtual void setup(const Params& p, std::span<const int> in) = 0;

  // A gain or limit as n values: a single number applies to every joint, else it needs n numbers (InputError
  // at the parameter otherwise). Once n is known: in setup().
  Eigen::VectorXd per_joint(const Params& p, const std::string& name) const;
  // Same for a parameter that may be absent (then n copies of `fallback`).
  Eigen::VectorXd per_joint_or(const Params& p, const std::string& name, double fallback) const;

  // tau_max: |tau_i| <= tau_max_i (infinity when the parameter is absent). limit() is one joint's, for a loop
  // that computes the torque and stores it once (a separate pass over values just stored by single writes
  // stalls on reading them back as pairs).
  double limit(int i, double tau_i) const { return std::clamp(tau_i, -tau_max_[i], tau_max_[i]); }
  void saturate(std::span<double> tau) const {
    for (size_t i = 0; i < tau.size(); ++i) tau[i] = limit(static_cast<int>(i), tau[i]);
  }
  bool limited() const { return limited_; }
  double tau_max(int i) const { return tau_max_[i]; }

  bool connected_at_finalize(int port) const { return port >= 0 && connected_[static_cast<size_t>(port)]; }

  int n_ = 0;

 private:
  int fixed_n_;
  bool limited_ = false;
  Eigen::VectorXd tau_max_;
  std::vector<char> connected_;
};

// Schema entry of tau_max, for the BlockInfo of each controller.
ParamSpec tau_max_param();

// Sliding-mode switching function per eq. 38 of the paper (sign, with sign(0) = 0) or, with a boundary layer
// phi > 0, its continuous approximation sat(s / phi) (Slotine & Li, Applied Nonlinear Control, 7.3).
inline double switching(double s, double phi) {
  if (phi > 0) return std::clamp(s / phi, -1.0, 1.0);
  return static_cast<double>((s > 0) - (s < 0));
}

}  // namespace blocksim
