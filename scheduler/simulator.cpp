#include "scheduler/simulator.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "scheduler/engine.hpp"
#include "scheduler/solver.hpp"
#include "util/number_format.hpp"

namespace blocksim {

Engine::Engine(Context& ctx, const SolverSpec& solver, const RunOptions& options)
    : c_(ctx), d_(ctx.diagram()), s_(solver), opt_(options) {
  select_scopes();
  c_.open_streams(opt_.record ? opt_.stream_dir : std::string());
  order_ = live_order();
  log_dt_ = s_.log_dt > 0 ? s_.log_dt : s_.dt;
  log_grid_ = Grid(log_dt_);
  double smallest = std::min(s_.dt, log_dt_);
  for (size_t b : order_) {
    if (c_.slot(b).discrete) smallest = std::min(smallest, c_.slot(b).period);
  }
  tol_ = 1e-9 * smallest;
  for (size_t b : order_) c_.block(b).breakpoints(s_.t_end, breakpoints_);
  breakpoints_.erase(std::remove_if(breakpoints_.begin(), breakpoints_.end(),
                                    [&](double t) { return !(t > tol_ && t < s_.t_end - tol_); }),
                     breakpoints_.end());
  std::sort(breakpoints_.begin(), breakpoints_.end());
  breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
  for (size_t b = 0; b < c_.num_blocks(); ++b) {
    const auto& slot = c_.slot(b);
    if (!live_[b]) continue;
    if (!slot.discrete && slot.io.nx_ > 0) stateful_.push_back(b);
    if (slot.discrete) discrete_.push_back(b);
  }
  stage_order_ = stage_order();
  // The NaN scan reads the outputs of live blocks only, as few contiguous runs: the others are never computed
  // in this run and hold their initial zeros.
  std::vector<std::pair<size_t, size_t>> outputs;
  for (size_t b = 0; b < c_.num_blocks(); ++b) {
    const auto& slot = c_.slot(b);
    if (live_[b] && slot.out_size > 0) outputs.emplace_back(slot.out_begin, slot.out_size);
  }
  std::sort(outputs.begin(), outputs.end());
  for (const auto& [begin, size] : outputs) {
    if (!scanned_.empty() && scanned_.back().first + scanned_.back().second == begin)
      scanned_.back().second += size;
    else
      scanned_.emplace_back(begin, size);
  }
  if (opt_.record) c_.reserve_log_rows(static_cast<size_t>(std::floor(s_.t_end / log_dt_ + 1e-9)) + 2);
}

RunResult Engine::run(void (*solver)(Engine&)) {
  c_.reset();
  start_ = std::chrono::steady_clock::now();
  work_ = &c_.work(10);
  if (!major(0.0)) return result_;
  solver(*this);
  result_.t = t_;
  return result_;
}

void Engine::select_scopes() {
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
std::vector<size_t> Engine::live_order() {
  const size_t n = c_.num_blocks();
  live_.assign(n, 0);
  std::vector<size_t> stack;
  auto mark = [&](size_t b) {
    if (!live_[b]) live_[b] = 1, stack.push_back(b);
  };
  for (size_t b = 0; b < n; ++b) {
    if (c_.slot(b).io.nx_ > 0 || c_.slot(b).io.nz_ > 0) mark(b);
  }
  for (const auto& log : c_.logs()) {
    if (log.enabled) mark(log.block);
  }
  while (!stack.empty()) {
    const size_t b = stack.back();
    stack.pop_back();
    for (const OutputRef& src : d_.compiled(b).sources) {
      if (src.valid()) mark(src.block);
    }
  }
  // Which outputs the live blocks read, so that a block may skip the others (BlockIo::output_read).
  for (size_t b = 0; b < n; ++b) c_.slot(b).io.out_read_ = 0;
  for (size_t b = 0; b < n; ++b) {
    if (!live_[b]) continue;
    for (const OutputRef& src : d_.compiled(b).sources) {
      if (src.valid() && src.port < 64) c_.slot(src.block).io.out_read_ |= std::uint64_t{1} << src.port;
    }
  }
  // A block listed twice (order_blocks in diagram.cpp: an early entry for the outputs that read only its
  // states, then the full one after its feedthrough inputs) needs the second call only when something reads
  // one of its feedthrough outputs; otherwise that call would only recompute the state outputs.
  const auto reads_feedthrough_output = [&](size_t b) {
    const auto& outs = c_.block(b).output_ports();
    for (size_t i = 0; i < outs.size(); ++i) {
      if (outs[i].feedthrough && c_.slot(b).io.output_read(static_cast<int>(i))) return true;
    }
    return false;
  };
  std::vector<char> listed(n, 0);
  std::vector<size_t> order;
  for (size_t b : d_.order()) {
    if (!live_[b] || (listed[b] && !reads_feedthrough_output(b))) continue;
    listed[b] = 1;
    order.push_back(b);
  }
  return order;
}

// What a solver stage between major steps runs: the continuous blocks with states (their derivatives read
// their inputs, and may read their own outputs) and, transitively, the continuous blocks whose outputs those
// read. The others - blocks that feed only scopes, discrete blocks or nothing that integrates - keep the
// outputs of the last major step, and that is all anything reads of them: scopes and discrete blocks run at
// major steps only, where every live block runs. Nor do sources whose outputs change only at major steps
// (constant, step, pulse: SampleTime::Constant and PiecewiseConstant) run there: a stage would compute the
// values they already hold.
std::vector<size_t> Engine::stage_order() const {
  const auto fixed_in_minor_steps = [&](size_t b) {
    const SampleTime kind = d_.compiled(b).def.info->sample_time;
    return kind == SampleTime::Constant || kind == SampleTime::PiecewiseConstant;
  };
  std::vector<char> needed(c_.num_blocks(), 0);
  std::vector<size_t> stack(stateful_.begin(), stateful_.end());
  for (size_t b : stateful_) needed[b] = 1;
  while (!stack.empty()) {
    const size_t b = stack.back();
    stack.pop_back();
    for (const OutputRef& src : d_.compiled(b).sources) {
      if (!src.valid() || needed[src.block] || c_.slot(src.block).discrete || fixed_in_minor_steps(src.block))
        continue;
      needed[src.block] = 1;
      stack.push_back(src.block);
    }
  }
  std::vector<size_t> order;
  for (size_t b : order_) {
    if (needed[b]) order.push_back(b);
  }
  return order;
}

void Engine::major_outputs(double t) {
  for (size_t b : order_) {
    Context::Slot& s = c_.slot(b);
    if (s.discrete && !hit(s, t)) continue;
    s.io.t = t;
    s.io.t_major = t;
    c_.block(b).outputs(s.io);
  }
}

bool Engine::major(double t) {
  t_ = t;
  major_outputs(t);
  if (!started_) {  // t = 0: blocks may take their initial states from their inputs (Block::start)
    started_ = true;
    bool changed = false;
    for (size_t b : order_) changed = c_.block(b).start(c_.slot(b).io) || changed;
    if (changed) major_outputs(t);
  }
  if (!check_finite(t)) return false;
  if (opt_.record && t >= log_grid_.at(next_log_) - tol_) {
    c_.record(t);
    while (log_grid_.at(next_log_) <= t + tol_) ++next_log_;
    if (opt_.monitor != nullptr && !opt_.monitor->keep_going(c_, t)) {
      fail("stopped by its monitor at t=" + format_number(t), "");
      result_.stopped = true;
      return false;
    }
  }
  for (size_t b : discrete_) {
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

double Engine::next_hit_after(double t) const {
  double next = s_.t_end;
  for (size_t b : discrete_) {
    const auto& s = c_.slot(b);
    next = std::min(next, s.offset + static_cast<double>(s.hit) * s.period);
  }
  while (bp_ < breakpoints_.size() && breakpoints_[bp_] <= t + tol_) ++bp_;
  if (bp_ < breakpoints_.size()) next = std::min(next, breakpoints_[bp_]);
  return next;
}

// ---- faults ----
namespace {
// Every major step scans the states and the live blocks' outputs, so this is written to vectorise: a double
// is NaN or Inf exactly when its exponent bits are all ones, and then adding one to the exponent field
// carries into the sign bit. OR-ing those sums over the array needs no branch and no 64-bit compare (which
// SSE2, the x86-64 baseline, lacks), so the loop runs two doubles at a time; an early exit would stop that.
bool all_finite(const double* p, size_t n) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL, kExponentOne = 0x0010000000000000ULL;
  std::uint64_t carry = 0;
  for (size_t i = 0; i < n; ++i) carry |= (std::bit_cast<std::uint64_t>(p[i]) & kExponent) + kExponentOne;
  return (carry >> 63) == 0;
}
}  // namespace

bool Engine::check_finite(double t) {
  // Fast path: everything finite.
  bool finite = all_finite(c_.x().data(), c_.x().size());
  for (const auto& [begin, size] : scanned_) finite = finite && all_finite(c_.signals().data() + begin, size);
  if (finite) return true;
  fail_nonfinite(t);
  return false;
}

void Engine::fail_nonfinite(double t) {
  // A block that said why it failed names itself; then a state that went bad names its block; otherwise the
  // first block in execution order whose output is bad (everything after it may only have inherited the
  // NaN).
  for (size_t b = 0; b < c_.num_blocks(); ++b) {
    if (const char* why = c_.slot(b).fault) {
      const std::string& name = d_.block(b).name;
      return fail(block_prefix(name) + why + " at t=" + format_number(t), name);
    }
  }
  for (size_t b = 0; b < c_.num_blocks(); ++b) {
    const auto& s = c_.slot(b);
    const auto nx = static_cast<size_t>(s.io.nx_);
    if (!all_finite(s.io.x_, nx)) return fail_block(b, s.io.x_, nx, t, "state");
  }
  for (size_t b : order_) {
    const auto& s = c_.slot(b);
    const double* out = c_.signals().data() + s.out_begin;
    if (!all_finite(out, s.out_size)) return fail_block(b, out, s.out_size, t, "output");
  }
  for (size_t b : stateful_) {
    const auto& s = c_.slot(b);
    const auto nx = static_cast<size_t>(s.io.nx_);
    if (!all_finite(s.io.xdot_, nx)) return fail_block(b, s.io.xdot_, nx, t, "state derivative");
  }
  fail("the solution became NaN or Inf at t=" + format_number(t), "");
}

void Engine::fail_block(size_t b, const double* p, size_t n, double t, const char* what) {
  bool nan = false;
  for (size_t i = 0; i < n; ++i) nan = nan || std::isnan(p[i]);
  const std::string& name = d_.block(b).name;
  fail("block '" + name + "' produced " + (nan ? "NaN" : "Inf") + " at t=" + format_number(t) + " (in its " +
           what + ")",
       name);
}

void Engine::fail(std::string message, std::string block) {
  result_.ok = false;
  result_.message = std::move(message);
  result_.block = std::move(block);
  result_.t = t_;
}

bool Engine::budget_exceeded(double t) {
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

const Solver* find_solver(const std::string& method) {
  static constexpr Solver kSolvers[] = {
      {"euler", true, run_euler},
      {"rk4", true, run_rk4},
      {"dopri5", false, run_dopri5},
  };
  for (const Solver& s : kSolvers) {
    if (method == s.method) return &s;
  }
  return nullptr;
}

void check_solver(const Diagram& diagram, const SolverSpec& solver) {
  validate_solver(solver);
  const Solver* s = find_solver(solver.method);
  if (s == nullptr || !s->fixed_step) return;
  for (size_t b = 0; b < diagram.blocks().size(); ++b) {
    const auto& st = diagram.block(b).sample_time;
    if (!st) continue;
    for (double v : {st->period, st->offset}) {
      const double r = v / solver.dt;
      if (std::abs(r - std::round(r)) > 1e-6) {
        throw InputError(st->loc,
                         block_prefix(diagram.block(b).name) + "sample time " + format_number(v) +
                             " is not a multiple of the solver step dt=" + format_number(solver.dt),
                         {"fixed-step solvers need discrete periods and offsets that are multiples of dt; "
                          "change dt or use dopri5, which lands on every sample hit"});
      }
    }
  }
}

RunResult simulate(Context& ctx, const SolverSpec& solver, const RunOptions& options) {
  check_solver(ctx.diagram(), solver);
  const Solver* s = find_solver(solver.method);
  if (s == nullptr) throw std::logic_error("no solver '" + solver.method + "'");  // validate_solver said ok
  Engine engine(ctx, solver, options);
  const RunResult r = engine.run(s->run);
  ctx.close_streams();
  return r;
}

}  // namespace blocksim
