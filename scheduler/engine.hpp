#pragma once
// The state of one simulation run, shared by the solvers (scheduler/solver_*.cpp): the live execution order,
// time, sample hits, breakpoints, log times, the derivative evaluation and the faults. Internal to the
// scheduler; simulate() (scheduler/simulator.hpp) is the interface.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "scheduler/simulator.hpp"

namespace blocksim {

class Engine {
 public:
  Engine(Context& ctx, const SolverSpec& solver, const RunOptions& options);

  RunResult run(void (*solver)(Engine&));

  // ---- what the solvers use ----
  const SolverSpec& spec() const { return s_; }
  double t() const { return t_; }  // time of the current major step
  double tol() const { return tol_; }
  int nx() const { return c_.solver_states(); }
  double* x() { return c_.x().data(); }
  // Scratch vectors of solver_states() doubles, allocated once per Context.
  std::vector<std::vector<double>>& work() { return *work_; }
  RunResult& result() { return result_; }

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
  double next_log_time() const { return log_grid_.at(next_log_); }

  // The next time a step must land on after t: a sample hit, a breakpoint, or t_end.
  double next_hit_after(double t) const;

  // One major step at time t: outputs, NaN check, the scope row, discrete updates. False: stop the run
  // (a fault, the monitor, the budget); the result says why.
  bool major(double t);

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
      for (size_t b : stage_order_) {
        Context::Slot& s = c_.slot(b);
        s.io.t = t;
        s.io.t_major = t_;
        c_.block(b).outputs(s.io);
      }
    }
    for (size_t b : stateful_) {
      Context::Slot& s = c_.slot(b);
      s.io.t = t;
      s.io.t_major = t_;
      c_.block(b).derivatives(s.io);
    }
    ++result_.evaluations;
    return c_.xdot().data();
  }

  // After each accepted step: the blocks keep their states inside their limits.
  void constrain() {
    for (size_t b : stateful_) c_.block(b).constrain(c_.slot(b).io);
  }

  void fail(std::string message, std::string block);
  void fail_nonfinite(double t);

 private:
  void select_scopes();
  std::vector<size_t> live_order();
  std::vector<size_t> stage_order() const;
  bool hit(const Context::Slot& s, double t) const {
    return t >= s.offset + static_cast<double>(s.hit) * s.period - tol_;
  }
  void major_outputs(double t);
  bool check_finite(double t);
  void fail_block(size_t b, const double* p, size_t n, double t, const char* what);
  bool budget_exceeded(double t);

  Context& c_;
  const Diagram& d_;
  const SolverSpec& s_;
  const RunOptions& opt_;
  std::vector<char> live_;           // per block: runs in this simulation
  std::vector<size_t> order_;        // execution order of the live blocks
  std::vector<size_t> stage_order_;  // those a solver stage runs (stage_order())
  std::vector<size_t> stateful_, discrete_;
  std::vector<std::pair<size_t, size_t>> scanned_;  // (begin, size) in the signals: the live blocks' outputs
  std::vector<double> breakpoints_;
  std::vector<std::vector<double>>* work_ = nullptr;
  mutable size_t bp_ = 0;
  double log_dt_ = 0, tol_ = 0, t_ = 0;
  Grid log_grid_{1.0};  // the log_dt grid (its 1 / log_dt once per run)
  long long next_log_ = 0;
  unsigned budget_check_ = 0;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  RunResult result_;
};

}  // namespace blocksim
