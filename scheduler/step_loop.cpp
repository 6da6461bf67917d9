// The step loop every solver runs in, and the events: a solver step toward the next time that must be
// landed on, the surfaces' signs at its end, the crossing located on the solver's dense output, the left
// limit logged, the blocks' event handlers, the major step at the right limit, the solver restarted.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "scheduler/engine.hpp"
#include "util/number_format.hpp"

namespace blocksim {

void step_loop(Engine& e, Solver& solver);
double locate_crossing(Engine& e, Solver& solver, double t0, double t1);

namespace {

// +1 rising, -1 falling, 0: no crossing from a to b in direction `dir` (Crossing's definition).
signed char crossing(double a, double b, Crossing dir) {
  const bool rising = a < 0 && b >= 0, falling = a > 0 && b <= 0;
  if (rising && (dir == Crossing::Rising || dir == Crossing::Either)) return 1;
  if (falling && (dir == Crossing::Falling || dir == Crossing::Either)) return -1;
  return 0;
}

}  // namespace

void Engine::surfaces(std::vector<double>& g) {
  if (zc_blocks_.empty()) return;
  for (size_t k = 0; k < zc_blocks_.size(); ++k) {
    const size_t b = zc_blocks_[k];
    if (!block_on_.empty() && !block_on_[b]) {  // in a disabled subsystem: its surfaces hold their values
      if (&g != &g_ref_)
        std::copy(g_ref_.begin() + zc_begin_[k], g_ref_.begin() + zc_begin_[k + 1], g.begin() + zc_begin_[k]);
      continue;
    }
    Context::Slot& s = c_.slot(b);
    c_.block(b).zero_crossings(s.io, std::span<double>(g.data() + zc_begin_[k], zc_begin_[k + 1] - zc_begin_[k]));
  }
  ++result_.stats.zero_crossing_evaluations;
}

void Engine::surfaces_at(double t, std::vector<double>& g) {
  run_outputs(run_zc_, t);
  surfaces(g);
}

// A surface left at zero or barely past it by an event (a ball reset at the floor, a hair below it, moving
// up) is judged by where it goes next, as CVODE's root finder does: its reference value is taken a little
// later along the new trajectory (x + d xdot at t + d, d = 100 event_tol), so that its next crossing in the
// same direction is seen even when the next step both leaves zero and comes back.
void Engine::surfaces_just_after(double t) {
  const int nx = c_.solver_states();
  double* x = c_.x().data();
  double* saved = (*work_)[10].data();
  std::copy(x, x + nx, saved);
  const double d = 100 * s_.event_tol * std::max(1.0, std::abs(t));
  const double* xdot = eval_here(t, true);
  for (int i = 0; i < nx; ++i) x[i] += d * xdot[i];
  surfaces_at(t + d, g_mid_);
  std::copy(saved, saved + nx, x);
  g_ref_t_ = t + d;
  const auto sign = [](double v) { return (v > 0) - (v < 0); };
  for (size_t i = 0; i < g_ref_.size(); ++i) {
    if (sign(g_ref_[i]) != sign(g_mid_[i])) g_ref_[i] = g_mid_[i];
  }
}

bool Engine::crossed(const std::vector<double>& before, const std::vector<double>& after) {
  // No surface moved (the constants of blocks whose modes a fixed-step solver does not use, at every major
  // step): a value equal to itself crosses nothing, and one compare of the whole is cheaper than a test per
  // surface and direction.
  if (fired_.empty()) return false;
  if (std::memcmp(before.data(), after.data(), sizeof(double) * fired_.size()) == 0) {
    std::fill(fired_.begin(), fired_.end(), static_cast<signed char>(0));
    return false;
  }
  bool any = false;
  for (size_t i = 0; i < fired_.size(); ++i) {
    fired_[i] = crossing(before[i], after[i], zc_dir_[i]);
    any = any || fired_[i] != 0;
  }
  return any;
}

bool Engine::handle_events(double t, bool& ok) {
  bool changed = false;
  // An absolute span (events per second of simulated time), widened only where time itself is coarser.
  const double span = std::max(s_.zeno_span, 1e-12 * std::abs(t));
  const auto n = static_cast<long long>(recent_events_.size());
  for (size_t k = 0; k < zc_blocks_.size(); ++k) {
    const Fired fired(fired_.data() + zc_begin_[k], zc_begin_[k + 1] - zc_begin_[k]);
    if (std::all_of(fired.begin(), fired.end(), [](signed char f) { return f == 0; })) continue;
    const size_t b = zc_blocks_[k];
    Context::Slot& s = c_.slot(b);
    s.io.t = t;
    s.io.t_major = t;
    changed = c_.block(b).event(s.io, fired) || changed;
    for (size_t i = 0; i < fired.size(); ++i) {
      if (fired[i] == 0) continue;
      ++result_.stats.events;
      if (opt_.record_events) result_.events.push_back({t, b, static_cast<int>(i), fired[i]});
    }
    // Zeno: this event and the zeno_events before it all within zeno_span (a cascade at one instant, or
    // events that come ever faster, or chatter that time cannot pass).
    double& slot = recent_events_[static_cast<size_t>(events_seen_ % n)];
    const bool zeno = events_seen_ >= n && t - slot < span;
    slot = t;
    ++events_seen_;
    if (zeno) {
      const std::string& name = d_.block(b).name;
      fail(block_prefix(name) + std::to_string(n + 1) + " events within " + format_number(span) +
               " s, the last one at t=" + format_number(t) +
               " (Zeno behaviour: the events come ever faster and time cannot pass them); model what the "
               "system does in the limit (a ball at rest below a speed, a friction that sticks), or raise "
               "solver.zeno_events (now " + std::to_string(s_.zeno_events) + ") or lower solver.zeno_span (now " +
               format_number(s_.zeno_span) + ")",
           name);
      ok = false;
      return changed;
    }
  }
  return changed;
}

// Brackets the earliest crossing inside the last step [t0, t1] on the solver's dense output, from the
// surfaces g_ref_ at t0 and g_new_ at t1 (fired_: those that crossed). Returns the bracket's right end tr,
// within event_tol of the crossing, where each fired surface is past zero; fired_ then holds the surfaces
// that cross inside the final bracket and g_new_ their values at tr. The states are left at some trial time.
// The Illinois variant of regula falsi on the earliest secant estimate, with a bisection when it stalls.
double locate_crossing(Engine& e, Solver& solver, double t0, double t1) {
  std::vector<double>& g_lo = e.g_lo_;
  std::vector<double>& g_hi = e.g_new_;
  std::copy(e.g_ref_.begin(), e.g_ref_.end(), g_lo.begin());
  // The reference may be from a little after t0 (surfaces_just_after): the bracket starts where it is from.
  double tl = e.g_ref_t_ > t0 && e.g_ref_t_ < t1 ? e.g_ref_t_ : t0, tr = t1, weight_lo = 1, weight_hi = 1;
  int kept = 0;  // which end the last iteration kept: +1 tl, -1 tr
  double width_before = tr - tl;
  const double width_tol = e.s_.event_tol * std::max(1.0, std::abs(t1));
  for (int iter = 0; iter < 200 && tr - tl > width_tol; ++iter) {
    double tm = tr;
    for (size_t i = 0; i < g_lo.size(); ++i) {
      if (e.fired_[i] == 0) continue;
      const double a = weight_lo * g_lo[i], b = weight_hi * g_hi[i];
      const double ti = tr - b * (tr - tl) / (b - a);
      if (std::isfinite(ti)) tm = std::min(tm, ti);
    }
    if (iter % 4 == 3) {
      if (tr - tl > 0.5 * width_before) tm = 0.5 * (tl + tr);
      width_before = tr - tl;
    }
    tm = std::clamp(tm, tl + 0.25 * width_tol, tr - 0.25 * width_tol);
    if (!(tm > tl && tm < tr)) tm = 0.5 * (tl + tr);
    if (!(tm > tl && tm < tr)) break;  // adjacent doubles: as narrow as time can be
    solver.interpolate(tm, e.x());
    e.surfaces_at(tm, e.g_mid_);
    bool before_tm = false;
    for (size_t i = 0; i < g_lo.size(); ++i)
      before_tm = before_tm || crossing(g_lo[i], e.g_mid_[i], e.zc_dir_[i]) != 0;
    if (before_tm) {
      tr = tm;
      std::copy(e.g_mid_.begin(), e.g_mid_.end(), g_hi.begin());
      weight_lo = kept == 1 ? 0.5 * weight_lo : 1;
      weight_hi = 1, kept = 1;
    } else {
      tl = tm;
      std::copy(e.g_mid_.begin(), e.g_mid_.end(), g_lo.begin());
      weight_hi = kept == -1 ? 0.5 * weight_hi : 1;
      weight_lo = 1, kept = -1;
    }
    e.crossed(g_lo, g_hi);
  }
  return tr;
}

// The loop. After each step of a variable-step solver the surfaces are evaluated at its end with the modes
// held; where one crossed, the event is taken at the located time: the log rows before it from the dense
// output, its left limit logged, the blocks' event handlers, the major step there (the right limit,
// logged), and the events that the jumps of that major step set off at the same instant (a reset that trips
// a relay), until none is left or the Zeno guard stops the run. Then the solver restarts from there.
void step_loop(Engine& e, Solver& solver) {
  const SolverSpec& s = e.s_;
  const SolverInfo& info = e.info_;
  const int nx = e.nx();
  const bool events = !e.zc_blocks_.empty() && !info.fixed_step;
  auto& w = e.work();
  double *x_saved = w[10].data(), *x_step = w[11].data();
  solver.restart();

  // Rows at the log times before `until` inside the last step, from the dense output; x() is kept.
  const auto interpolated_rows = [&](double until) {
    if (info.lands_on_logs || !e.opt_.record || e.next_log_time() >= until - e.tol_) return true;
    std::copy(e.x(), e.x() + nx, x_saved);
    while (e.next_log_time() < until - e.tol_) {
      const double tl = e.next_log_time();
      solver.interpolate(tl, e.x());
      e.run_outputs(e.run_held_, tl);
      if (!e.check_finite(tl) || !e.log_row(tl)) return false;
    }
    std::copy(x_saved, x_saved + nx, e.x());
    return true;
  };

  while (e.t_ < s.t_end - e.tol_) {
    bool breakpoint = false;
    double stop = std::min(e.next_hit_after(e.t_, &breakpoint), s.t_end);
    const bool jump_only = nx == 0 && !info.fixed_step;  // nothing to integrate: straight to what comes next
    // A variable-step solver that lands on log times stops there (the fixed-step ones do on their grid).
    // (Only when rows are recorded: without them the log grid does not advance.)
    if (e.opt_.record && ((info.lands_on_logs && !info.fixed_step) || jump_only)) {
      const double log = e.next_log_time();
      if (log < stop - e.tol_) stop = log, breakpoint = false;
    }
    const double t0 = e.t_;
    double t1 = stop;
    if (!jump_only) {
      t1 = solver.step(stop);
      if (std::isnan(t1)) return;
      if (nx > 0 && info.fixed_step) {
        e.constrain();
      } else if (nx > 0) {  // a state a block moved back inside its limits: the solver's history is void
        std::copy(e.x(), e.x() + nx, x_step);
        e.constrain();
        if (std::memcmp(x_step, e.x(), sizeof(double) * static_cast<size_t>(nx)) != 0) breakpoint = true;
      }
    }
    ++e.stats().steps;

    if (events) {
      std::copy(e.x(), e.x() + nx, x_step);
      e.surfaces_at(t1, e.g_new_);
      if (e.crossed(e.g_ref_, e.g_new_)) {
        const double tr = locate_crossing(e, solver, t0, t1);
        if (tr < t1)
          solver.interpolate(tr, e.x());
        else
          std::copy(x_step, x_step + nx, e.x());
        if (!interpolated_rows(tr)) return;
        e.t_ = tr;
        e.run_outputs(e.run_held_, tr);  // the left limit
        if (!e.check_finite(tr)) return;
        if (e.opt_.record && !e.log_row(tr)) return;
        std::vector<double>& g_left = e.g_lo_;
        std::copy(e.g_new_.begin(), e.g_new_.end(), g_left.begin());
        for (;;) {
          bool ok = true;
          e.handle_events(tr, ok);
          if (!ok || !e.major(tr, true)) return;
          e.surfaces(e.g_ref_);
          if (!e.crossed(g_left, e.g_ref_)) break;
          std::copy(e.g_ref_.begin(), e.g_ref_.end(), g_left.begin());
        }
        e.surfaces_just_after(tr);
        solver.restart();
        e.restart_ = false;
        continue;
      }
      std::copy(x_step, x_step + nx, e.x());
    }

    if (!interpolated_rows(t1)) return;
    if (!e.major(t1)) return;
    if (events) e.surfaces(e.g_ref_), e.g_ref_t_ = t1;
    if ((breakpoint && t1 >= stop - e.tol_) || e.restart_) solver.restart(), e.restart_ = false;
  }
}

}  // namespace blocksim
