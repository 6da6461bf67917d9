#include "scheduler/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "util/number_format.hpp"

namespace blocksim {

namespace {

class Engine {
 public:
  Engine(Context& ctx, const SolverSpec& solver, const RunOptions& options)
      : c_(ctx), d_(ctx.diagram()), s_(solver), opt_(options) {
    select_scopes();
    order_ = live_order();
    log_dt_ = s_.log_dt > 0 ? s_.log_dt : s_.dt;
    double smallest = std::min(s_.dt, log_dt_);
    for (int b : order_) {
      if (c_.slot(b).discrete) smallest = std::min(smallest, c_.slot(b).period);
    }
    tol_ = 1e-9 * smallest;
    for (int b : order_) c_.block(b).breakpoints(s_.t_end, breakpoints_);
    breakpoints_.erase(std::remove_if(breakpoints_.begin(), breakpoints_.end(),
                                      [&](double t) { return !(t > tol_ && t < s_.t_end - tol_); }),
                       breakpoints_.end());
    std::sort(breakpoints_.begin(), breakpoints_.end());
    breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
    for (int b = 0; b < c_.num_blocks(); ++b) {
      const auto& slot = c_.slot(b);
      if (!live_[static_cast<size_t>(b)]) continue;
      if (!slot.discrete && slot.io.nx_ > 0) stateful_.push_back(b);
      if (slot.discrete) discrete_.push_back(b);
    }
    if (opt_.record) c_.reserve_log_rows(static_cast<size_t>(std::floor(s_.t_end / log_dt_ + 1e-9)) + 2);
  }

  RunResult run() {
    c_.reset();
    start_ = std::chrono::steady_clock::now();
    const int nx = c_.solver_states();
    auto& work = c_.work(10);
    if (!major(0.0)) return result_;
    if (s_.method == "dopri5") {
      run_dopri5(nx, work);
    } else {
      run_fixed(nx, work);
    }
    result_.t = t_;
    return result_;
  }

 private:
  void select_scopes() {
    auto& logs = c_.logs();
    for (size_t i = 0; i < logs.size(); ++i) {
      logs[i].enabled =
          opt_.record && (opt_.scopes.empty() || std::find(opt_.scopes.begin(), opt_.scopes.end(),
                                                           static_cast<int>(i)) != opt_.scopes.end());
    }
  }

  // The execution order without the blocks nothing observable depends on: live are the blocks with states
  // (their derivatives and updates read their inputs), the scopes being recorded, and everything they read
  // from, transitively.
  std::vector<int> live_order() {
    const int n = c_.num_blocks();
    live_.assign(static_cast<size_t>(n), 0);
    std::vector<int> stack;
    auto mark = [&](int b) {
      if (!live_[static_cast<size_t>(b)]) live_[static_cast<size_t>(b)] = 1, stack.push_back(b);
    };
    for (int b = 0; b < n; ++b) {
      if (c_.slot(b).io.nx_ > 0 || c_.slot(b).io.nz_ > 0) mark(b);
    }
    for (const auto& log : c_.logs()) {
      if (log.enabled) mark(log.block);
    }
    while (!stack.empty()) {
      const int b = stack.back();
      stack.pop_back();
      for (int i = 0; i < static_cast<int>(d_.input_widths(b).size()); ++i) {
        if (const OutputRef src = d_.source(b, i); src.valid()) mark(src.block);
      }
    }
    std::vector<int> order;
    for (int b : d_.order()) {
      if (live_[static_cast<size_t>(b)]) order.push_back(b);
    }
    return order;
  }

  // k * step, computed as k / N when step is 1/N for a whole N: 1001 / 10000 prints as 0.1001, whereas
  // 1001 * 1e-4 gives 0.10010000000000001. Same grid, readable CSV times.
  static double grid_time(long long k, double step) {
    const double inv = 1.0 / step;
    const double n = std::round(inv);
    if (n >= 1 && std::abs(inv - n) < 1e-9 * n) return static_cast<double>(k) / n;
    return static_cast<double>(k) * step;
  }

  // ---- one major step at time t ----
  bool hit(const Context::Slot& s, double t) const {
    return t >= s.offset + static_cast<double>(s.hit) * s.period - tol_;
  }

  void major_outputs(double t) {
    for (int b : order_) {
      Context::Slot& s = c_.slot(b);
      if (s.discrete && !hit(s, t)) continue;
      s.io.t = t;
      s.io.t_major = t;
      c_.block(b).outputs(s.io);
    }
  }

  bool major(double t) {
    t_ = t;
    major_outputs(t);
    if (!started_) {  // t = 0: blocks may take their initial states from their inputs (Block::start)
      started_ = true;
      bool changed = false;
      for (int b : order_) changed = c_.block(b).start(c_.slot(b).io) || changed;
      if (changed) major_outputs(t);
    }
    if (!check_finite(t)) return false;
    if (opt_.record && t >= grid_time(next_log_, log_dt_) - tol_) {
      c_.record(t);
      while (grid_time(next_log_, log_dt_) <= t + tol_) ++next_log_;
      if (opt_.monitor != nullptr && !opt_.monitor->keep_going(c_, t)) {
        fail("stopped by its monitor at t=" + format_number(t), "");
        result_.stopped = true;
        return false;
      }
    }
    for (int b : discrete_) {
      Context::Slot& s = c_.slot(b);
      if (!hit(s, t)) continue;
      c_.block(b).update(s.io);
      if (s.io.nx_ > 0) {  // a continuous-state block run discrete: forward Euler at its hits
        c_.block(b).derivatives(s.io);
        for (int i = 0; i < s.io.nx_; ++i) s.io.x_[i] += s.period * s.io.xdot_[i];
        c_.block(b).constrain(s.io);
      }
      while (hit(s, t)) ++s.hit;
    }
    return !budget_exceeded(t);
  }

  double next_hit_after(double t) const {
    double next = s_.t_end;
    for (int b : discrete_) {
      const auto& s = c_.slot(b);
      next = std::min(next, s.offset + static_cast<double>(s.hit) * s.period);
    }
    while (bp_ < breakpoints_.size() && breakpoints_[bp_] <= t + tol_) ++bp_;
    if (bp_ < breakpoints_.size()) next = std::min(next, breakpoints_[bp_]);
    return next;
  }

  // ---- derivatives of the solver-integrated states at (t, x) ----
  void eval(double t, const double* x, double* dx, bool outputs) {
    double* cx = c_.x().data();
    const int nx = c_.solver_states();
    if (x != cx) std::copy(x, x + nx, cx);
    if (outputs) {
      for (int b : order_) {
        Context::Slot& s = c_.slot(b);
        if (s.discrete) continue;
        s.io.t = t;
        s.io.t_major = t_;
        c_.block(b).outputs(s.io);
      }
    }
    for (int b : stateful_) {
      Context::Slot& s = c_.slot(b);
      s.io.t = t;
      s.io.t_major = t_;
      c_.block(b).derivatives(s.io);
    }
    std::copy(c_.xdot().data(), c_.xdot().data() + nx, dx);
    ++result_.evaluations;
  }

  void constrain() {
    for (int b : stateful_) c_.block(b).constrain(c_.slot(b).io);
  }

  // ---- fixed step: euler, rk4 ----
  void run_fixed(int nx, std::vector<std::vector<double>>& w) {
    const bool rk4 = s_.method == "rk4";
    double* x = c_.x().data();
    double *k1 = w[0].data(), *k2 = w[1].data(), *k3 = w[2].data(), *k4 = w[3].data(), *xt = w[4].data(),
           *x0 = w[5].data();
    long long k = 0;
    while (t_ < s_.t_end - tol_) {
      const double grid = std::min(grid_time(k + 1, s_.dt), s_.t_end);
      const double t_next = std::min(grid, next_hit_after(t_));
      const double h = t_next - t_, t0 = t_;
      if (nx > 0) {
        eval(t0, x, k1, false);
        if (!rk4) {
          for (int i = 0; i < nx; ++i) x[i] += h * k1[i];
        } else {
          std::copy(x, x + nx, x0);  // eval() writes each stage's state into the context
          for (int i = 0; i < nx; ++i) xt[i] = x0[i] + 0.5 * h * k1[i];
          eval(t0 + 0.5 * h, xt, k2, true);
          for (int i = 0; i < nx; ++i) xt[i] = x0[i] + 0.5 * h * k2[i];
          eval(t0 + 0.5 * h, xt, k3, true);
          for (int i = 0; i < nx; ++i) xt[i] = x0[i] + h * k3[i];
          eval(t0 + h, xt, k4, true);
          for (int i = 0; i < nx; ++i) x[i] = x0[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        }
        constrain();
      }
      if (t_next >= grid - tol_) ++k;
      ++result_.steps;
      if (!major(t_next >= grid - tol_ ? grid : t_next)) return;
    }
  }

  // ---- dopri5 (Hairer, Nørsett & Wanner, coefficients of DOPRI5) ----
  void run_dopri5(int nx, std::vector<std::vector<double>>& w) {
    static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    static constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                            a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                            a54 = -212.0 / 729, a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                            a64 = 49.0 / 176, a65 = -5103.0 / 18656, a71 = 35.0 / 384, a73 = 500.0 / 1113,
                            a74 = 125.0 / 192, a75 = -2187.0 / 6784, a76 = 11.0 / 84;
    static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                            e6 = 22.0 / 525, e7 = -1.0 / 40;
    double* x = c_.x().data();
    double *k1 = w[0].data(), *k2 = w[1].data(), *k3 = w[2].data(), *k4 = w[3].data(), *k5 = w[4].data(),
           *k6 = w[5].data(), *k7 = w[6].data(), *xt = w[7].data(), *x0 = w[8].data(), *x5 = w[9].data();
    double h = s_.dt > 0 ? s_.dt : 1e-3;
    if (s_.max_step > 0) h = std::min(h, s_.max_step);
    while (t_ < s_.t_end - tol_) {
      double stop = std::min(next_hit_after(t_), grid_time(next_log_, log_dt_));
      stop = std::min(stop, s_.t_end);
      if (nx == 0) {
        ++result_.steps;
        if (!major(stop)) return;
        continue;
      }
      std::copy(x, x + nx, x0);
      eval(t_, x0, k1, false);
      const double t0 = t_;
      for (;;) {
        if (s_.max_step > 0) h = std::min(h, s_.max_step);
        bool land = false;
        double hs = h;
        if (t0 + h >= stop - tol_) hs = stop - t0, land = true;
        for (int i = 0; i < nx; ++i) xt[i] = x0[i] + hs * a21 * k1[i];
        eval(t0 + c2 * hs, xt, k2, true);
        for (int i = 0; i < nx; ++i) xt[i] = x0[i] + hs * (a31 * k1[i] + a32 * k2[i]);
        eval(t0 + c3 * hs, xt, k3, true);
        for (int i = 0; i < nx; ++i) xt[i] = x0[i] + hs * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
        eval(t0 + c4 * hs, xt, k4, true);
        for (int i = 0; i < nx; ++i)
          xt[i] = x0[i] + hs * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
        eval(t0 + c5 * hs, xt, k5, true);
        for (int i = 0; i < nx; ++i)
          xt[i] = x0[i] + hs * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
        eval(t0 + hs, xt, k6, true);
        for (int i = 0; i < nx; ++i)
          x5[i] = x0[i] + hs * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
        eval(t0 + hs, x5, k7, true);
        double err = 0;
        for (int i = 0; i < nx; ++i) {
          const double e = hs * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
          const double sc = s_.atol + s_.rtol * std::max(std::abs(x0[i]), std::abs(x5[i]));
          err += (e / sc) * (e / sc);
        }
        err = std::sqrt(err / nx);
        if (!std::isfinite(err)) {
          std::copy(x5, x5 + nx, x);
          fail_nonfinite(t0 + hs);
          return;
        }
        if (err <= 1.0) {
          std::copy(x5, x5 + nx, x);
          const double factor = std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
          if (!land)
            h = hs * factor;
          else
            h = std::max(h, hs * factor);  // a shortened landing step says little about the next one
          constrain();
          ++result_.steps;
          if (!major(land ? stop : t0 + hs)) return;
          break;
        }
        ++result_.rejected;
        h = hs * std::max(0.2, 0.9 * std::pow(err, -0.2));
        if (h < 1e-14 * std::max(1.0, std::abs(t0))) {
          fail("step size underflow at t=" + format_number(t0) +
                   ": the system is too stiff or discontinuous for dopri5",
               "");
          return;
        }
      }
    }
  }

  // ---- faults ----
  static bool all_finite(const double* p, int n) {
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(p[i])) return false;
    }
    return true;
  }

  bool check_finite(double t) {
    const double* x = c_.x().data();
    const double* sig = c_.signals().data();
    // Fast path: everything finite.
    if (all_finite(x, static_cast<int>(c_.x().size())) &&
        all_finite(sig, static_cast<int>(c_.signals().size())))
      return true;
    fail_nonfinite(t);
    return false;
  }

  void fail_nonfinite(double t) {
    // A block that said why it failed names itself; then a state that went bad names its block; otherwise the
    // first block in execution order whose output is bad (everything after it may only have inherited the
    // NaN).
    for (int b = 0; b < c_.num_blocks(); ++b) {
      if (const char* why = c_.slot(b).fault) {
        const std::string& name = d_.block(b).name;
        return fail("block '" + name + "': " + why + " at t=" + format_number(t), name);
      }
    }
    for (int b = 0; b < c_.num_blocks(); ++b) {
      const auto& s = c_.slot(b);
      if (!all_finite(s.io.x_, s.io.nx_)) return fail_block(b, s.io.x_, s.io.nx_, t, "state");
    }
    for (int b : order_) {
      const auto& s = c_.slot(b);
      const double* out = c_.signals().data() + s.out_begin;
      if (!all_finite(out, s.out_size)) return fail_block(b, out, s.out_size, t, "output");
    }
    for (int b : stateful_) {
      const auto& s = c_.slot(b);
      if (!all_finite(s.io.xdot_, s.io.nx_))
        return fail_block(b, s.io.xdot_, s.io.nx_, t, "state derivative");
    }
    fail("the solution became NaN or Inf at t=" + format_number(t), "");
  }

  void fail_block(int b, const double* p, int n, double t, const char* what) {
    bool nan = false;
    for (int i = 0; i < n; ++i) nan = nan || std::isnan(p[i]);
    const std::string& name = d_.block(b).name;
    fail("block '" + name + "' produced " + (nan ? "NaN" : "Inf") + " at t=" + format_number(t) +
             " (in its " + what + ")",
         name);
  }

  void fail(std::string message, std::string block) {
    result_.ok = false;
    result_.message = std::move(message);
    result_.block = std::move(block);
    result_.t = t_;
  }

  bool budget_exceeded(double t) {
    if ((++budget_check_ & 255) != 0) return false;
    if (opt_.cancel && opt_.cancel->load(std::memory_order_relaxed)) {
      fail("run cancelled at t=" + format_number(t), "");
      return true;
    }
    if (opt_.wall_budget_s > 0) {
      const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (used > opt_.wall_budget_s) {
        fail("run exceeded its time budget of " + format_number(opt_.wall_budget_s) +
                 " s at t=" + format_number(t),
             "");
        return true;
      }
    }
    return false;
  }

  Context& c_;
  const Diagram& d_;
  const SolverSpec& s_;
  const RunOptions& opt_;
  std::vector<char> live_;  // per block: runs in this simulation
  std::vector<int> order_;  // execution order of the live blocks
  std::vector<int> stateful_, discrete_;
  std::vector<double> breakpoints_;
  mutable size_t bp_ = 0;
  double log_dt_ = 0, tol_ = 0, t_ = 0;
  long long next_log_ = 0;
  unsigned budget_check_ = 0;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  RunResult result_;
};

}  // namespace

void check_solver(const Diagram& diagram, const SolverSpec& solver) {
  validate_solver(solver);
  if (solver.method == "dopri5") return;
  for (int b = 0; b < diagram.num_blocks(); ++b) {
    const auto& st = diagram.block(b).sample_time;
    if (!st) continue;
    for (double v : {st->period, st->offset}) {
      const double r = v / solver.dt;
      if (std::abs(r - std::round(r)) > 1e-6) {
        throw InputError(st->loc,
                         "block '" + diagram.block(b).name + "': sample time " + format_number(v) +
                             " is not a multiple of the solver step dt=" + format_number(solver.dt),
                         {"fixed-step solvers need discrete periods and offsets that are multiples of dt; "
                          "change dt or use dopri5, which lands on every sample hit"});
      }
    }
  }
}

RunResult simulate(Context& ctx, const SolverSpec& solver, const RunOptions& options) {
  check_solver(ctx.diagram(), solver);
  Engine engine(ctx, solver, options);
  return engine.run();
}

}  // namespace blocksim
