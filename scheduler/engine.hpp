#pragma once
// The state of one simulation run, shared by the solvers (scheduler/solver_*.cpp) and the step loop
// (scheduler/step_loop.cpp): the live execution order, time, sample hits, breakpoints, log times, the
// derivative evaluation, the zero-crossing surfaces and the faults. Internal to the scheduler; simulate()
// (scheduler/simulator.hpp) is the interface.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scheduler/chain_rule.hpp"
#include "scheduler/simulator.hpp"
#include "scheduler/solver.hpp"

namespace blocksim {

class Engine {
 public:
  Engine(Context& ctx, const SolverSpec& solver, const SolverInfo& info, const RunOptions& options);

  RunResult run();

  // ---- what the solvers use ----
  const SolverSpec& spec() const { return s_; }
  double t() const { return t_; }  // time of the current major step
  double tol() const { return tol_; }
  int nx() const { return c_.solver_states(); }
  double* x() { return c_.x().data(); }
  // The absolute tolerance of each solver state: solver.atol, or the block's own `atol` for its states.
  const std::vector<double>& atol() const { return atol_; }
  // Scratch vectors of solver_states() doubles, allocated once per Context.
  std::vector<std::vector<double>>& work() { return *work_; }
  SolverStats& stats() { return result_.stats; }

  // k * step, computed as k / N when step is 1/N for a whole N: 1001 / 10000 prints as 0.1001, whereas
  // 1001 * 1e-4 gives 0.10010000000000001. Same grid, readable CSV times.
  class Grid {
   public:
    explicit Grid(double step) : step_(step) {
      const double inv = 1.0 / step, n = std::round(inv);
      if (n >= 1 && std::abs(inv - n) < 1e-9 * n) n_ = n;
    }
    double at(long long k) const {
      return n_ > 0 ? static_cast<double>(k) / n_ : static_cast<double>(k) * step_;
    }

   private:
    double step_, n_ = 0;  // n_: N, or 0 when step is not 1/N
  };

  // Derivatives of the solver-integrated states at (t, x) into dx; `outputs`: first compute at (t, x) the
  // outputs those derivatives read (a stage between major steps; stage_order()).
  void eval(double t, const double* x, double* dx, bool outputs) {
    double* cx = c_.x().data();
    const int nx = c_.solver_states();
    if (x != cx) std::copy(x, x + nx, cx);
    const double* xdot = eval_here(t, outputs);
    std::copy(xdot, xdot + nx, dx);
  }
  // The same at the state the context holds (x()), returning where the derivatives are: valid until the next
  // evaluation. For a solver that combines them as they come (rk4), without a copy.
  const double* eval_here(double t, bool outputs) {
    if (outputs) {
      read_at_stage(true);
      run_outputs(run_stage_, t);
      read_at_stage(false);
    }
    for (size_t b : stateful_) {
      Context::Slot& s = c_.slot(b);
      s.io.t = t;
      s.io.t_major = t_;
      c_.block(b).derivatives(s.io);
    }
    ++result_.stats.evaluations;
    return c_.xdot().data();
  }

  // After each accepted step: the blocks keep their states inside their limits.
  void constrain() {
    for (size_t b : stateful_) c_.block(b).constrain(c_.slot(b).io);
  }

  void fail(std::string message, std::string block);
  void fail_nonfinite(double t);

  // ---- the Jacobian from the blocks' partials (scheduler/jacobian.cpp) ----
  // Whether J = d f / d x of eval's derivative function can be assembled from the blocks' partials in this
  // run (solver.jacobian auto, and every block on a path from a state to a derivative provides them); if so
  // it lays out the storage, once, else `why` says why not. Called once, by a solver that uses a Jacobian.
  bool set_up_jacobian(std::string& why);
  // J at (t, x), dense column-major with leading dimension nx(), after set_up_jacobian() said yes: computes
  // the outputs at (t, x) first, as eval does, then the partials forward through the stage order. Counts no
  // derivative evaluation, allocates nothing.
  void jacobian(double t, const double* x, double* J);

 private:
  friend void step_loop(Engine& e, Solver& solver);                                // scheduler/step_loop.cpp
  friend double locate_crossing(Engine& e, Solver& solver, double t0, double t1);  // the same

  // ---- enabled and triggered subsystems (scheduler/conditional.cpp); nothing without them ----
  void set_up_groups();  // once per Engine, after the execution lists
  void start_groups();   // at t = 0: every subsystem disabled, its outports at 0
  // After a major step's outputs: which subsystems run now, and the outputs again if that changed.
  void major_groups(double t);
  // Which subsystems run now, from their control blocks' inputs, with their transitions applied; the
  // triggered ones only with `edges` (once per major step). True if that changed what runs.
  bool update_groups(double t, bool edges);
  void finish_triggers();  // after the discrete updates: the triggered ones' updates; they stop running
  void refilter();         // the execution lists from all_, without the blocks that do not run

  void select_scopes();
  std::vector<OrderEntry> live_order();
  // The entries of the blocks `roots` read, in execution order; in `units` as run_outputs takes them.
  std::vector<OrderEntry> reached_from(std::vector<size_t> roots, std::vector<size_t>& units) const;
  void lay_out_surfaces();
  void lay_out_atol();
  bool hit(const Context::Slot& s, double t) const {
    return t >= s.offset + static_cast<double>(s.hit) * s.period - tol_;
  }
  // Outputs of `units` (run_order_, run_stage_, run_zc_) at t with the modes held (a solver stage, an
  // interpolated log row, the left limit of an event); discrete blocks hold theirs.
  void run_outputs(const std::vector<size_t>& units, double t) {
    for (size_t b : units) {
      if (b >= loop_unit_) {
        solve_loop(b - loop_unit_, t, false);
        continue;
      }
      Context::Slot& s = c_.slot(b);
      s.io.t = t;
      s.io.t_major = t_;
      c_.block(b).outputs(s.io);
    }
  }
  void major_outputs(double t);
  // A block's outputs, port after port, into `to`; whether they differ from such a copy.
  void copy_outputs(size_t b, double* to) const;
  bool outputs_differ(size_t b, const double* from) const;
  // Solves algebraic loop k at t (Diagram::loops()); a failure leaves its outputs NaN, and fail_nonfinite
  // reports it.
  void solve_loop(size_t k, double t, bool major);
  bool check_finite(double t);
  bool check_finite_states() const;  // check_finite's scan of the states alone
  void fail_block(size_t b, const double* p, size_t n, double t, const char* what);
  bool budget_exceeded(double t);
  bool log_row(double t);  // one scope row at t and the monitor's look at it; false: the monitor stopped

  // ---- the step loop's parts (scheduler/step_loop.cpp) ----
  // The next time a step must land on after t: a sample hit, a breakpoint, or t_end. `breakpoint`: whether
  // that time is a breakpoint (outputs jump there: a multistep solver restarts).
  double next_hit_after(double t, bool* breakpoint = nullptr) const;
  double next_log_time() const { return log_grid_.at(next_log_); }
  // One major step at time t: outputs (modes decided), NaN check, the scope row if t is a log time (always,
  // with `force_row`: the right limit of an event), discrete updates; under a fixed-step solver, the events
  // whose surfaces changed sign since the last major step. False: stop the run (a fault, the monitor, the
  // budget); the result says why.
  bool major(double t, bool force_row = false);
  void surfaces(std::vector<double>& g);  // every surface, from the outputs as they are
  // Outputs of the blocks the surfaces read at (t, x in the context), modes held; then the surfaces.
  void surfaces_at(double t, std::vector<double>& g);
  // Which surfaces crossed from `before` to `after`, in their directions, into fired_ (+1, -1, 0). True if
  // any.
  bool crossed(const std::vector<double>& before, const std::vector<double>& after);
  void surfaces_just_after(double t);
  // The events of fired_ at t: every block's event(), the records, the Zeno count. Returns whether a state
  // changed; false in `ok` when the run must stop.
  bool handle_events(double t, bool& ok);

  Context& c_;
  const Diagram& d_;
  SolverSpec s_;  // the run's copy: max_step also holds the blocks' limits (Block::max_step)
  const SolverInfo& info_;
  const RunOptions& opt_;
  std::vector<char> live_;               // per block: runs in this simulation
  std::vector<OrderEntry> order_;        // execution order of the live blocks (Diagram::order())
  std::vector<OrderEntry> stage_order_;  // those a solver stage runs
  // The stage blocks of which a stage reads fewer outputs than a major step (an encoder angle that only a
  // sampled controller reads, at its hits): BlockIo::output_read says so at a stage (set_up_stage_reads).
  struct StageReads {
    size_t block;
    std::uint64_t stage, major;  // BlockIo::out_read_ at a stage and elsewhere
  };
  std::vector<StageReads> stage_reads_;
  void set_up_stage_reads();
  void read_at_stage(bool stage) {
    for (const StageReads& r : stage_reads_) c_.slot(r.block).io.out_read_ = stage ? r.stage : r.major;
  }
  // The same three orders (order_, stage_order_, zc_order_) as run, one outputs() call per entry: an
  // algebraic loop's blocks replaced by one entry loop_unit_ + k for loop k, which solves it. Without loops,
  // the blocks of the entries.
  std::vector<size_t> run_order_, run_stage_, run_zc_;
  // run_order_ without the discrete blocks: what an interpolated log row and an event's left limit compute
  // between major steps, where a discrete block holds the outputs of its last hit.
  std::vector<size_t> run_held_;
  size_t loop_unit_ = 0;  // the number of blocks
  std::vector<size_t> stateful_, discrete_;
  // Blocks with discrete states but no sample time (memory): update() at every major step, after the
  // sampled blocks' updates. A triggered subsystem's blocks are left out: they update at its edges only.
  std::vector<size_t> every_major_;
  std::vector<std::pair<size_t, size_t>> scanned_;  // (begin, size) in the signals: the live blocks' outputs
  std::vector<double> breakpoints_;
  std::vector<double> atol_;
  std::vector<std::vector<double>>* work_ = nullptr;
  mutable size_t bp_ = 0;
  double log_dt_ = 0, tol_ = 0, t_ = 0;
  Grid log_grid_{1.0};  // the log_dt grid (its 1 / log_dt once per run)
  long long next_log_ = 0;
  unsigned budget_check_ = 0;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  RunResult result_;

  // Zero-crossing surfaces: zc_blocks_[k] owns surfaces [zc_begin_[k], zc_begin_[k + 1]).
  std::vector<size_t> zc_blocks_, zc_begin_;
  std::vector<Crossing> zc_dir_;
  std::vector<OrderEntry> zc_order_;  // what computing the surfaces runs: their blocks, continuous sources
  std::vector<double> g_ref_, g_new_, g_mid_, g_lo_;
  double g_ref_t_ = 0;  // the time g_ref_ belongs to (a little after an event: surfaces_just_after)
  std::vector<signed char> fired_;
  // The times of the last zeno_events events, as a ring: Zeno when they all fall inside zeno_span.
  std::vector<double> recent_events_;
  long long events_seen_ = 0;

  struct GroupRun {
    bool enabled = false;       // its enable (and its parent's) says it may run
    bool running = false;       // its blocks run: enabled, and for a triggered one at an edge's major step
    bool trigger_high = false;  // the trigger signal was > 0 at the last major step
    double last_run = 0;        // time of its last trigger
    std::vector<size_t> members;
  };
  ChainRule jac_;  // the Jacobian from the blocks' partials (set_up_jacobian)

  std::vector<GroupRun> groups_;
  std::vector<char> block_on_;  // per block: runs now (empty without groups)
  std::vector<int> group_of_;
  struct Lists {
    std::vector<OrderEntry> order, stage, zc;
    std::vector<size_t> stateful, discrete, every_major, run_order, run_stage, run_zc, run_held;
  } all_;  // the execution lists with every block; order_, stage_order_, … are these filtered
  // What runs changed at the last major step, or a discrete block's outputs jumped at its hit (under a
  // multistep solver): the solver's history is void.
  bool restart_ = false;
  // A discrete block's outputs before its hit, to see whether they jumped (sized once: the widest block).
  std::vector<double> held_before_;
  // Whether a major step that logs no row may leave the outputs out (set_up_lean_majors): nothing reads them
  // there. Its check then scans the states only.
  bool lean_majors_ = false;
  void set_up_lean_majors();
};

}  // namespace blocksim
