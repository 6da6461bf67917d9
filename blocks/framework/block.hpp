#pragma once
// The block interface, in the spirit of a Simulink S-function or a Drake LeafSystem.
//
// A Block is built from its evaluated Params (one instance per simulation Context, so a block may keep
// parameter-derived constants as members). Its constructor declares ports; infer_widths()/finalize() settle
// widths and state sizes at compile time; outputs()/derivatives()/update() compute. Those three run in the
// simulation loop: no I/O, no global state, no heap allocation, and they must not change the block itself —
// everything that changes during a run lives in the Context and is reached through BlockIo.
#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace blocksim {

class Params;
namespace robot {
struct FactorsMemo;
}

inline constexpr int kInherit = 0;  // width decided at compile time from what is wired

// More breakpoints than this from one block in one run is almost surely a unit mistake (a period in ms
// written as s) and would make the breakpoint list itself a memory problem: breakpoints() refuses them.
inline constexpr double kMaxBreakpoints = 1e7;

// What the catalogue (`blocksim blocks`) says of a port. It is given where the port is declared, so the
// catalogue lists exactly the ports a block declares: it prints those of a block built from its type's
// BlockInfo::example.
struct PortDoc {
  PortDoc(std::string what_, std::string width_ = "") : what(std::move(what_)), width(std::move(width_)) {}
  std::string what;   // the signal: "measured joint positions"
  std::string width;  // how its width is decided ("width of u", "n"); empty: "inherited" or the fixed width
};

struct InputPort {
  std::string name;
  int width = kInherit;
  PortDoc doc;
  bool feedthrough = true;  // does outputs() read this input? (false breaks algebraic loops: integrators)
  bool optional = false;    // may be left unconnected: then it reads zeros of the width finalize() leaves
};

struct OutputPort {
  std::string name;
  int width = kInherit;
  PortDoc doc;
  // Does this output read the block's feedthrough inputs? false: from states alone (a plant's q), so a loop
  // through it is no algebraic loop. A block with such outputs and feedthrough inputs has two entries in the
  // order (Phase, scheduler/diagram.hpp): outputs() early, which must write these, then after its inputs for
  // the others, left out when nothing reads those; so derivatives() must not read a feedthrough output.
  bool feedthrough = true;
};

// The direction in which a zero-crossing surface g counts (Block::zero_crossings): Rising is g going from
// below zero to zero or above, Falling from above zero to zero or below; Either counts both. A surface that
// only touches zero, or stays there, does not cross.
enum class Crossing : std::uint8_t { Rising = 1, Falling = 2, Either = 3 };

// Which way a surface crossed in one event (Block::event): +1 rising, -1 falling, 0 it did not.
using Fired = std::span<const signed char>;

// What a block sees during one calculation: time, its inputs, outputs and states. Views into the Context.
class Context;
class Engine;
namespace testing {
class BlockHarness;
}

class BlockIo {
 public:
  double t = 0;        // evaluation time (a solver stage may be between major steps)
  double t_major = 0;  // time of the current major step: piecewise-constant sources read this, so an edge
                       // that the solver lands on exactly is never smeared into the step before it
  double period = 0;   // sample period of a discrete block (0 for continuous)
  // True in the outputs() of a major step, where a block with modes decides them from its inputs (a relay
  // switches, a saturation enters its limit); false at solver stages and at the left limit of an event,
  // where it computes with the modes it holds, so that every output is smooth inside a solver step and the
  // engine can locate where the surfaces cross.
  bool major = false;
  // True for the whole run when its solver locates zero crossings (dopri5, bdf, adams). The fixed-step
  // solvers (euler, rk4) do not: they look at the surfaces at major steps only, as Simulink's fixed-step
  // solvers do, and a block whose fixed-step behaviour predates events (the limited integrator) keeps it
  // there.
  bool locates_events = false;

  std::span<const double> in(int i) const { return {in_[i], static_cast<size_t>(in_w_[i])}; }
  std::span<double> out(int i) const { return {out_[i], static_cast<size_t>(out_w_[i])}; }
  // Whether anything in this run reads output i: an input of a block that runs, or a scope being recorded;
  // at a solver stage between major steps, an input of a block that runs there (scopes and discrete blocks
  // read at major steps only). outputs() may skip an output nothing reads (its values are then left as they
  // were), so a block whose derivatives() read one of its own outputs must compute that one regardless.
  // Always true outside a simulation, and for i >= 64. A block with outputs that read only its states and feedthrough inputs
  // gets two outputs() calls per evaluation, the second left out when nothing reads a feedthrough output:
  // the contract at OutputPort::feedthrough says what each call must write and what derivatives() may read.
  bool output_read(int i) const { return i >= 64 || ((out_read_ >> i) & 1U) != 0; }
  bool connected(int i) const { return in_connected_[i] != 0; }
  std::span<const double> x() const { return {x_, static_cast<size_t>(nx_)}; }  // continuous state
  std::span<double> x_mut() const { return {x_, static_cast<size_t>(nx_)}; }    // initialize/constrain only
  std::span<double> xdot() const { return {xdot_, static_cast<size_t>(nx_)}; }  // derivatives() writes
  std::span<double> z() const { return {z_, static_cast<size_t>(nz_)}; }        // discrete state
  // Modes: integers held as doubles (on/off, stuck/sliding, at a limit, the last sign), set at major steps
  // and events (Block::set_modes). They live in the Context like states, so a block never changes itself.
  std::span<double> mode() const { return {m_, static_cast<size_t>(nm_)}; }

  // Says why this calculation has no valid result (a mass matrix that is not positive definite, say). The
  // block still writes NaN where the result would go, so the simulator stops; the reason replaces "produced
  // NaN" in the message. `why` must outlive the run (a string literal), so reporting a fault never allocates;
  // the first reason of a run is kept.
  void fault(const char* why) const {
    if (fault_ != nullptr && *fault_ == nullptr) *fault_ = why;
  }
  // The same with one number the message needs (a buffer size to ask for): the engine writes `value` where
  // `why` has "{}", so the block still passes only a literal and allocates nothing.
  void fault(const char* why, double value) const {
    if (fault_ == nullptr || *fault_ != nullptr) return;
    *fault_ = why;
    if (fault_value_ != nullptr) *fault_value_ = value;
  }

  // The Context's memo of a model-based controller's dynamics (robot/factors_memo.hpp), shared by every
  // block of the run, for the controller to fill (robot::controller_torque) and the plant to solve with
  // (robot::fdyn). Which of the two runs first changes no bit of either, only whether work is saved. Null
  // outside a Context (a block harness without one): no reuse.
  robot::FactorsMemo* dynamics_memo() const { return memo_; }

  // Eigen views of the same memory.
  Eigen::Map<const Eigen::VectorXd> vin(int i) const { return {in_[i], in_w_[i]}; }
  Eigen::Map<Eigen::VectorXd> vout(int i) const { return {out_[i], out_w_[i]}; }
  Eigen::Map<const Eigen::VectorXd> vx() const { return {x_, nx_}; }
  Eigen::Map<Eigen::VectorXd> vxdot() const { return {xdot_, nx_}; }
  Eigen::Map<Eigen::VectorXd> vz() const { return {z_, nz_}; }

 private:
  // Wiring into the Context's buffers, set once by the Context (and by the block test harness, which plays
  // its part); the solver loop reads the state pointers directly.
  friend class Context;
  friend class Engine;
  friend class testing::BlockHarness;
  const double* const* in_ = nullptr;
  const int* in_w_ = nullptr;
  const char* in_connected_ = nullptr;
  double* const* out_ = nullptr;
  const int* out_w_ = nullptr;
  double* x_ = nullptr;
  double* xdot_ = nullptr;
  int nx_ = 0;
  double* z_ = nullptr;
  int nz_ = 0;
  double* m_ = nullptr;
  int nm_ = 0;
  const char** fault_ = nullptr;
  double* fault_value_ = nullptr;
  robot::FactorsMemo* memo_ = nullptr;
  std::uint64_t out_read_ = ~std::uint64_t{0};  // bit i: output i is read (set by the Engine for its run)
};

// Where Block::partials() writes a block's local partial derivatives: dense column-major matrices, one per
// pair, in storage the engine sizes once per run from the block's widths (no allocation per call) and zeroes
// before each call, so a block writes its nonzero entries only. With nx continuous states:
//   dy_dx(o)       d y_o / d x      width(y_o) x nx
//   dy_du(o, i)    d y_o / d u_i    width(y_o) x width(u_i)
//   dxdot_dx()     d xdot / d x     nx x nx
//   dxdot_du(i)    d xdot / d u_i   nx x width(u_i)
// The engine reads dy_du(o, i) only where input i and output o are both feedthrough (InputPort::feedthrough,
// OutputPort::feedthrough): outputs() does not read the other inputs, so those partials are zero.
class Partials {
 public:
  using Matrix = Eigen::Map<Eigen::MatrixXd>;
  Partials() = default;
  Partials(std::span<const int> out_w, std::span<const int> in_w, int nx);

  Matrix dy_dx(int o) { return at(static_cast<size_t>(o), out_w_[idx(o)], nx_); }
  Matrix dy_du(int o, int i) { return at(n_out() + idx(o) * n_in() + idx(i), out_w_[idx(o)], in_w_[idx(i)]); }
  Matrix dxdot_dx() { return at(n_out() * (1 + n_in()), nx_, nx_); }
  Matrix dxdot_du(int i) { return at(n_out() * (1 + n_in()) + 1 + idx(i), nx_, in_w_[idx(i)]); }
  void clear() { std::fill(data_.begin(), data_.end(), 0.0); }

 private:
  static size_t idx(int i) { return static_cast<size_t>(i); }
  size_t n_out() const { return out_w_.size(); }
  size_t n_in() const { return in_w_.size(); }
  Matrix at(size_t k, int rows, int cols) { return {data_.data() + begin_[k], rows, cols}; }
  std::vector<int> out_w_, in_w_;
  int nx_ = 0;
  std::vector<size_t> begin_;  // where each matrix starts in data_, in the order of the accessors above
  std::vector<double> data_;
};

class Block {
 public:
  virtual ~Block() = default;

  // The ports the constructor declared (add_input, add_output), in order.
  const std::vector<InputPort>& input_ports() const { return inputs_; }
  const std::vector<OutputPort>& output_ports() const { return outputs_; }
  int num_continuous_states() const { return nx_; }
  int num_discrete_states() const { return nz_; }
  int num_modes() const { return nm_; }
  // The zero-crossing surfaces finalize() declared, each with the direction it counts in.
  int num_zero_crossings() const { return static_cast<int>(crossings_.size()); }
  const std::vector<Crossing>& crossing_directions() const { return crossings_; }

  // Compile time. `in` holds the widths of wired inputs (0 = not known yet, or an unconnected optional
  // input); set each output width you can decide (leave 0 otherwise). Called repeatedly until nothing
  // changes; widths only ever grow. Default: fixed-width outputs keep their width, inherited ones take the
  // widest known input.
  virtual void infer_widths(std::span<const int> in, std::span<int> out) const;

  // Compile time, once all widths are known: check them (throw InputError via p.fail or p.fail_block), set
  // the width of unconnected optional inputs in `in`, and size states with set_states(). `p` holds the
  // parameters the block was built from (the same values), for errors at their locations and for parameters
  // that are expanded to a width known only now; a block need not keep a copy of them.
  // Default: accepts any widths, no states.
  virtual void finalize(std::span<int> in, std::span<const int> out, const Params& p);

  // Compile time and each run, for a block with a sample_time: refuse a period that makes its discrete form
  // unstable (its own difference equations, or the forward Euler x += T x' the engine applies to the
  // continuous states of a block made discrete), with p.fail at the parameter to change. Default: any period.
  virtual void check_period(double /*period*/, const Params& /*p*/) const {}

  // Initial states (and initial held outputs of discrete blocks). Default: zeros.
  virtual void initialize(const BlockIo& io) const;

  // Once per run, after every block's outputs at t = 0 and before the first row is logged or a state moves: a
  // block may set its continuous states from its inputs here (Simulink's integrator with an external initial
  // condition; an integral sliding surface that starts on the surface). Return true if a state changed: the
  // outputs at t = 0 are then computed again. Default: nothing.
  virtual bool start(const BlockIo& /*io*/) const { return false; }

  virtual void outputs(const BlockIo& io) const = 0;
  virtual void derivatives(const BlockIo& /*io*/) const {}
  // Discrete states, at sample hits; a block with discrete states but neither a sample_time nor continuous
  // states (memory) at every major step, after the log row and the sampled blocks' updates.
  virtual void update(const BlockIo& /*io*/) const {}
  // After each accepted step: keep continuous states inside limits (a limited integrator). Default: nothing.
  virtual void constrain(const BlockIo& /*io*/) const {}
  // Times in (0, t_end] where outputs jump (step edges, pulse edges): every solver lands on them.
  virtual void breakpoints(double /*t_end*/, std::vector<double>& /*times*/) const {}
  // The longest step a variable-step solver (dopri5, bdf, adams) may take while this block runs, read once
  // per run after finalize(); the run takes the smallest of these and solver.max_step. 0: no limit. A
  // transport delay gives its delay, so that no solver stage reads its input beyond the last major step.
  virtual double max_step() const { return 0; }

  // Hybrid blocks (docs/ARCHITECTURE.md, "Events"). The values of the surfaces set_zero_crossings()
  // declared, at io.t from the block's inputs, states and modes: the engine watches their signs between
  // major steps, and where one crosses in its direction it locates the time (variable-step solvers; the
  // fixed-step ones look at each major step only), computes every output there with the modes held (the
  // left limit, logged), calls event(), then takes a major step (the right limit, logged too). A surface
  // may depend on the modes (a relay watches its off point while on): the engine reads it again after
  // every major step.
  virtual void zero_crossings(const BlockIo& /*io*/, std::span<double> /*g*/) const {}
  // At an event in which some of this block's surfaces crossed (`fired`, one entry per surface), with every
  // output computed at the left limit: change modes, or reset continuous states (io.x_mut()), reading the
  // inputs as they are there (an integrator's reset value that reads its own state output). Return true if
  // a state changed, so the solver restarts from it. Default: nothing (modes that follow the inputs are
  // set in outputs() at the major step that follows).
  virtual bool event(const BlockIo& /*io*/, Fired /*fired*/) const { return false; }

  // Jacobians (bdf, adams: README, "Solvers"; docs/ARCHITECTURE.md). Whether partials() gives this block's
  // local partial derivatives exactly; decided once a block is finalized (it may depend on parameters and
  // widths). Default: not provided. When a block on a path from a state to a derivative does not provide
  // them, the solver takes difference quotients of the whole derivative function instead.
  virtual bool provides_partials() const { return false; }
  // The partials of what outputs() (with io.major false: the modes held) and derivatives() compute at io.t
  // from the inputs and states as they are, into `d` (zero on entry). Between the corners the modes mark
  // they are piecewise constant (a saturation at its limit: 0). Called only when provides_partials(), after
  // the engine computed every output at this point; no allocation, like outputs().
  virtual void partials(const BlockIo& /*io*/, Partials& /*d*/) const {}

 protected:
  // Each returns the new port's index. Numbered ports (u1, u2, … whose count is a parameter) get the same
  // doc, so that the catalogue shows them as one line "u1…un".
  int add_input(std::string name, int width, PortDoc doc, bool feedthrough = true, bool optional = false) {
    inputs_.push_back({std::move(name), width, std::move(doc), feedthrough, optional});
    return static_cast<int>(inputs_.size()) - 1;
  }
  int add_output(std::string name, int width, PortDoc doc, bool feedthrough = true) {
    outputs_.push_back({std::move(name), width, std::move(doc), feedthrough});
    return static_cast<int>(outputs_.size()) - 1;
  }
  void set_states(int continuous, int discrete) { nx_ = continuous, nz_ = discrete; }
  void set_modes(int n) { nm_ = n; }  // in finalize(); initialize() sets their values (default zeros)
  void set_zero_crossings(std::vector<Crossing> directions) { crossings_ = std::move(directions); }

 private:
  std::vector<InputPort> inputs_;
  std::vector<OutputPort> outputs_;
  std::vector<Crossing> crossings_;
  int nx_ = 0;
  int nz_ = 0;
  int nm_ = 0;
};

}  // namespace blocksim
