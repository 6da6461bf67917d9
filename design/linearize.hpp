#pragma once
// Linearising a diagram between named signals at an operating point (`blocksim linearize`, and under
// `bode`, `margins` and `trim`). The diagram is evaluated as a function of its states and of signals
// injected at output ports, f(x, u) -> (x' or x[k+1], y), with loop openings held at their operating-point
// values; its derivatives come from the blocks' partials by the chain rule (scheduler/chain_rule.hpp) where
// every block on the way gives them, and from central differences of f otherwise.
#include <memory>
#include <string>
#include <vector>

#include "design/linear_model.hpp"
#include "design/points.hpp"
#include "scheduler/context.hpp"
#include "scheduler/chain_rule.hpp"

namespace blocksim::design {

// The states, and the signals a trim found, of an operating point (`--op FILE`, written by `trim`).
struct OperatingPoint {
  double t = 0;
  std::vector<std::pair<std::string, std::vector<double>>> states;   // block name -> its states
  std::vector<std::pair<std::string, std::vector<double>>> signals;  // "block.port" -> held value
};
OperatingPoint read_operating_point(const std::string& path);
std::string to_yaml(const OperatingPoint& op);

struct LinearizeOptions {
  std::vector<std::string> in, out, open;
  double at = -1;            // >= 0: simulate to this time first
  std::string op_file;       // or take the states from this file
  double step = 1e-6;        // central differences: h = step * max(1, |value|)
  bool force_differences = false;
  // trim: no --in or --out needed, and a fixed output need not depend on a free input (it may depend on
  // the states alone).
  bool trim = false;
};

// f(x, u) of one diagram, for the linearisation and the trim. Throws InputError for points that make no
// sense and for what it cannot linearise (several sample rates or offsets, memory blocks).
//
// A sampled loop - continuous blocks and sampled blocks of one rate T - is modelled at its sample hits,
// as the engine runs it: at a hit the outputs are computed and the sampled blocks update; in between the
// continuous blocks integrate with the sampled blocks' outputs held (zero-order hold). Its model is
// discrete, x = [continuous; sampled] at the hits: the continuous part's A and B, from the held outputs
// and the inputs, are discretised exactly by zero-order hold at T (design/sampling.hpp) and combined with
// the hit's partials.
class DiagramFunction {
 public:
  DiagramFunction(std::shared_ptr<const Diagram> d, const LinearizeOptions& o, const SolverSpec& solver);

  int nx() const { return static_cast<int>(state_names_.size()); }
  int nu() const { return static_cast<int>(u_names_.size()); }
  int ny() const { return static_cast<int>(y_names_.size()); }
  double sample_time() const { return period_; }
  bool hybrid() const { return hybrid_; }  // continuous and sampled states
  double t() const { return t_; }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& u_names() const { return u_names_; }
  const std::vector<std::string>& y_names() const { return y_names_; }
  Eigen::VectorXd x0() const { return x0_; }
  long long evaluations() const { return evaluations_; }
  Context& context() { return *ctx_; }

  // x' (continuous) or x[k+1] (sampled) into f, the --out elements into y, at states x and --in offsets u.
  // A sampled loop: the sampled states' x[k+1] and the continuous states' x' just after the hit.
  void eval(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f, Eigen::VectorXd& y);
  // The model at (x, u): exact where the blocks allow, else central differences. `reduce`: a sampled model
  // without the states that are no part of its dynamics (design/linearize.cpp); trim needs them all.
  LinearModel linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, bool reduce = true);
  // Holds the --in signal `k` at its operating value plus u (trim's free inputs, written to the op file).
  std::vector<std::pair<std::string, std::vector<double>>> held_signals(const Eigen::VectorXd& u) const;
  // The states as the op file writes them.
  std::vector<std::pair<std::string, std::vector<double>>> block_states(const Eigen::VectorXd& x) const;

 private:
  struct Special {  // an output port that is injected, held, or both
    OutputRef port;
    long u_begin = -1;           // its elements' columns in the full u (every element of the port)
    bool held = false;
    std::vector<double> value;   // held: the value its readers see (before u)
    std::vector<double> raw;     // what its block computed last
  };
  void set_state(const Eigen::VectorXd& x);
  // Every block's outputs; with `held`, the sampled blocks' outputs are not computed but held at it (the
  // values between hits of a sampled loop, injections not included).
  void outputs(bool major, const Eigen::VectorXd* held = nullptr);
  // A sampled loop's hit: the sampled states' next values, the held outputs, the --out elements.
  void hit(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& next, Eigen::VectorXd& v, Eigen::VectorXd& y);
  // Its continuous states' derivatives between hits, with the sampled outputs held at v.
  void flow(const Eigen::VectorXd& x, const Eigen::VectorXd& v, const Eigen::VectorXd& u, Eigen::VectorXd& xdot);
  void update_sampled();
  void read_outputs(Eigen::VectorXd& y) const;
  void linearize_hybrid(const Eigen::VectorXd& x, const Eigen::VectorXd& u, LinearModel& m);
  Eigen::VectorXd full_u(const Eigen::VectorXd& u) const;

  std::shared_ptr<const Diagram> d_;
  std::unique_ptr<Context> ctx_;
  LinearizeOptions o_;
  std::vector<OrderEntry> order_, chain_order_;
  std::vector<size_t> stateful_, sampled_;
  std::vector<Special> special_;
  std::vector<std::vector<int>> special_of_;  // per block: indices into special_
  std::vector<SignalPoint> in_, out_;
  std::vector<long> u_cols_;   // the selected --in elements' columns in the full u
  long full_nu_ = 0;
  std::vector<std::pair<OutputRef, int>> y_src_;  // (port, element) per output
  std::vector<std::string> state_names_, u_names_, y_names_;
  std::vector<double*> state_ptr_;   // each state element in the Context
  std::vector<size_t> state_block_;  // its block
  Eigen::VectorXd x0_, ufull_;
  bool discrete_ = false, hybrid_ = false;
  double period_ = 0, offset_ = 0, t_ = 0;
  long nc_ = 0;  // a sampled loop's continuous states, first in x
  struct HeldPort {
    OutputRef port;
    long begin;  // in v
  };
  std::vector<HeldPort> held_ports_;  // a sampled loop: every output port of its sampled blocks
  long nv_ = 0;
  long long evaluations_ = 0;
  ChainRule chain_, flow_chain_;  // flow_chain_: a sampled loop's flow, d x' / d (x, v, u)
  std::vector<size_t> flow_u_col_;  // each selected --in element's column there
  bool exact_ = false, flow_exact_ = false;
  std::string why_not_exact_;
};

}  // namespace blocksim::design
