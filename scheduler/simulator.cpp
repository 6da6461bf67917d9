#include "scheduler/simulator.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "scheduler/engine.hpp"
#include "scheduler/solver.hpp"
#include "util/number_format.hpp"

namespace blocksim {

Engine::Engine(Context& ctx, const SolverSpec& solver, const SolverInfo& info, const RunOptions& options)
    : c_(ctx), d_(ctx.diagram()), s_(solver), info_(info), opt_(options) {
  select_scopes();
  c_.open_streams(opt_.record ? opt_.stream_dir : std::string(), opt_.log_queue_rows, opt_.log_writer);
  order_ = live_order();
  log_dt_ = s_.log_dt > 0 ? s_.log_dt : s_.dt;
  log_grid_ = Grid(log_dt_);
  double smallest = std::min(s_.dt, log_dt_);
  for (const OrderEntry& e : order_) {
    if (c_.slot(e.block).discrete) smallest = std::min(smallest, c_.slot(e.block).period);
  }
  tol_ = 1e-9 * smallest;
  // The blocks' own step limits (Block::max_step: a transport delay's delay) join solver.max_step.
  for (const OrderEntry& e : order_) {
    const double limit = c_.block(e.block).max_step();
    if (limit > 0) s_.max_step = s_.max_step > 0 ? std::min(s_.max_step, limit) : limit;
  }
  for (const OrderEntry& e : order_) c_.block(e.block).breakpoints(s_.t_end, breakpoints_);
  breakpoints_.erase(std::remove_if(breakpoints_.begin(), breakpoints_.end(),
                                    [&](double t) { return !(t > tol_ && t < s_.t_end - tol_); }),
                     breakpoints_.end());
  std::sort(breakpoints_.begin(), breakpoints_.end());
  breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
  for (size_t b = 0; b < c_.num_blocks(); ++b) {
    auto& slot = c_.slot(b);
    slot.io.locates_events = !info_.fixed_step;
    if (!live_[b]) continue;
    if (!slot.discrete && slot.io.nx_ > 0) stateful_.push_back(b);
    if (slot.discrete) discrete_.push_back(b);
    const int g = d_.block(b).group;
    // A block with discrete states but neither a sample time nor continuous states (memory) steps them at
    // every major step; one with continuous states too (pid_controller) keeps its discrete form for when it
    // is given a sample_time.
    if (!slot.discrete && slot.io.nz_ > 0 && slot.io.nx_ == 0 &&
        (g < 0 || !d_.groups()[static_cast<size_t>(g)].trigger))
      every_major_.push_back(b);
  }
  stage_order_ = reached_from(stateful_, run_stage_);
  set_up_stage_reads();
  size_t widest = 0;
  for (size_t u : run_order_) {
    if (u < loop_unit_ && c_.slot(u).discrete) {
      const Context::Slot& s = c_.slot(u);
      size_t width = 0;
      for (size_t i = 0; i < c_.block(u).output_ports().size(); ++i)
        width += static_cast<size_t>(s.io.out_w_[i]);
      widest = std::max(widest, width);
      continue;
    }
    run_held_.push_back(u);
  }
  held_before_.assign(widest, 0.0);
  lay_out_surfaces();
  lay_out_atol();
  set_up_groups();
  set_up_lean_majors();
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
  if (opt_.record_events) result_.events.reserve(1024);
}

// At a solver stage only the stage blocks run, so an output that none of them reads is read by nobody there:
// what a scope or a discrete block reads is computed again at the next major step, before they read it. The
// masks come from the stage order of every block (conditional subsystems only ever remove readers).
void Engine::set_up_stage_reads() {
  std::vector<std::uint64_t> read(c_.num_blocks(), 0);
  std::vector<char> seen(c_.num_blocks(), 0);
  for (const OrderEntry& e : stage_order_) {
    for (const OutputRef& src : d_.compiled(e.block).sources) {
      if (src.valid() && src.port < 64) read[src.block] |= std::uint64_t{1} << src.port;
    }
  }
  for (const OrderEntry& e : stage_order_) {
    if (seen[e.block]) continue;
    seen[e.block] = 1;
    const std::uint64_t major = c_.slot(e.block).io.out_read_;
    if ((read[e.block] & major) != major) stage_reads_.push_back({e.block, read[e.block] & major, major});
  }
}

// A major step's outputs are read by the scope row (at log times), the discrete blocks' updates, the
// surfaces, the subsystems' control inputs, the modes a block decides there (io.major), an algebraic loop's
// next initial guess, and the first stage of the next step under rk4, Euler and dopri5. Under CVODE, with
// none of those in the diagram, every derivative evaluation computes the outputs it reads itself, so at a
// major step without a row they would be computed for nothing: one more evaluation's worth of work per step
// (HIRES: 976 steps beside CVODE's 1530 evaluations). The stage blocks must not read a block that runs at
// major steps only, though: a step or pulse source changes there. Constant sources keep the outputs of the
// first major step, which is always complete, as is the last. A NaN that only an output shows is still
// found: the derivatives that read it fail CVODE's next evaluation (scopes' own inputs are checked at rows).
void Engine::set_up_lean_majors() {
  lean_majors_ = !info_.reuses_major_outputs && discrete_.empty() && every_major_.empty() &&
                 zc_blocks_.empty() && groups_.empty() && d_.loops().empty();
  if (!lean_majors_) return;
  std::vector<char> stage(c_.num_blocks(), 0);
  for (const OrderEntry& e : stage_order_) stage[e.block] = 1;
  for (const OrderEntry& e : order_) {
    if (c_.slot(e.block).io.nm_ > 0) lean_majors_ = false;
  }
  for (const OrderEntry& e : stage_order_) {
    for (const OutputRef& src : d_.compiled(e.block).sources) {
      if (src.valid() && !stage[src.block] &&
          d_.compiled(src.block).def.info->sample_time != SampleTime::Constant)
        lean_majors_ = false;
    }
  }
}

RunResult Engine::run() {
  c_.reset();
  start_groups();
  start_ = std::chrono::steady_clock::now();
  work_ = &c_.work(12);
  if (major(0.0)) {
    const std::unique_ptr<Solver> solver = info_.make(*this);
    step_loop(*this, *solver);
    solver->add_stats(result_.stats);
  }
  result_.t = t_;
  result_.stats.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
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
// (their derivatives and updates read their inputs) or zero-crossing surfaces (their events are observable),
// the scopes being recorded, and everything they read from, transitively.
std::vector<OrderEntry> Engine::live_order() {
  const size_t n = c_.num_blocks();
  live_.assign(n, 0);
  std::vector<size_t> stack;
  auto mark = [&](size_t b) {
    if (!live_[b]) live_[b] = 1, stack.push_back(b);
  };
  for (size_t b = 0; b < n; ++b) {
    const Block& blk = c_.block(b);
    if (c_.slot(b).io.nx_ > 0 || c_.slot(b).io.nz_ > 0 || blk.num_zero_crossings() > 0) mark(b);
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
  // A LateOutputs entry (Phase) runs only when something reads one of the block's feedthrough outputs;
  // otherwise it would only compute the state outputs of its EarlyOutputs entry again.
  const auto reads_feedthrough_output = [&](size_t b) {
    const auto& outs = c_.block(b).output_ports();
    for (size_t i = 0; i < outs.size(); ++i) {
      if (outs[i].feedthrough && c_.slot(b).io.output_read(static_cast<int>(i))) return true;
    }
    return false;
  };
  std::vector<OrderEntry> order;
  loop_unit_ = n;
  run_order_.clear();
  const auto& loops = d_.loops();
  size_t next_loop = 0;  // loops are in order of their position
  const std::vector<OrderEntry>& all = d_.order();
  for (size_t p = 0; p < all.size(); ++p) {
    if (next_loop < loops.size() && loops[next_loop].position == p) {
      // A loop is one unit, live as a whole: its blocks read one another. Its entries are its blocks.
      const AlgebraicLoop& loop = loops[next_loop];
      if (live_[loop.blocks.front()]) {
        run_order_.push_back(loop_unit_ + next_loop);
        order.insert(order.end(), all.begin() + static_cast<std::ptrdiff_t>(p),
                     all.begin() + static_cast<std::ptrdiff_t>(p + loop.blocks.size()));
      }
      p += loop.blocks.size() - 1;
      ++next_loop;
      continue;
    }
    const OrderEntry& e = all[p];
    if (!live_[e.block] || (e.phase == Phase::LateOutputs && !reads_feedthrough_output(e.block))) continue;
    order.push_back(e);
    run_order_.push_back(e.block);
  }
  return order;
}

// What a solver stage between major steps runs to compute what `roots` read (the continuous blocks with
// states, whose derivatives read their inputs and may read their own outputs; or the blocks with surfaces):
// the roots and, transitively, the continuous blocks whose outputs they read, in execution order. The
// others - blocks that feed only scopes, discrete blocks or nothing that integrates - keep the outputs of the
// last major step, and that is all anything reads of them: scopes and discrete blocks run at major steps
// only, where every live block runs. Nor do sources whose outputs change only at major steps (constant,
// step, pulse: SampleTime::Constant and PiecewiseConstant) run there: a stage would compute the values they
// already hold.
std::vector<OrderEntry> Engine::reached_from(std::vector<size_t> roots, std::vector<size_t>& units) const {
  const auto fixed_in_minor_steps = [&](size_t b) {
    const SampleTime kind = d_.compiled(b).def.info->sample_time;
    return kind == SampleTime::Constant || kind == SampleTime::PiecewiseConstant;
  };
  std::vector<char> needed(c_.num_blocks(), 0);
  for (size_t b : roots) needed[b] = 1;
  std::vector<size_t> stack = std::move(roots);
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
  std::vector<OrderEntry> order;
  for (const OrderEntry& e : order_) {
    if (needed[e.block]) order.push_back(e);
  }
  units.clear();
  for (size_t u : run_order_) {
    const size_t b = u >= loop_unit_ ? d_.loops()[u - loop_unit_].blocks.front() : u;
    if (needed[b]) units.push_back(u);
  }
  return order;
}

// The surfaces of the live blocks, laid out once per run; the blocks whose outputs they read.
void Engine::lay_out_surfaces() {
  for (const auto& [b, phase] : order_) {
    const Block& blk = c_.block(b);
    if (blk.num_zero_crossings() == 0 || c_.slot(b).discrete) continue;
    if (phase == Phase::LateOutputs) continue;  // the block's EarlyOutputs entry came first
    zc_blocks_.push_back(b);
    zc_begin_.push_back(zc_dir_.size());
    for (Crossing dir : blk.crossing_directions()) zc_dir_.push_back(dir);
  }
  zc_begin_.push_back(zc_dir_.size());
  zc_order_ = reached_from(zc_blocks_, run_zc_);
  for (auto* g : {&g_ref_, &g_new_, &g_mid_, &g_lo_}) g->assign(zc_dir_.size(), 0.0);
  fired_.assign(zc_dir_.size(), 0);
  recent_events_.assign(static_cast<size_t>(std::max(1, s_.zeno_events)), 0.0);
}

// solver.atol for every state, or the block's own `atol` (one value, or one per state) for its states.
void Engine::lay_out_atol() {
  atol_.assign(static_cast<size_t>(c_.solver_states()), s_.atol);
  for (size_t b : stateful_) {
    const auto& given = d_.block(b).atol;
    if (given.empty()) continue;
    const Context::Slot& s = c_.slot(b);
    for (int i = 0; i < s.io.nx_; ++i)
      atol_[s.x_begin + static_cast<size_t>(i)] =
          given.size() == 1 ? given[0] : given[static_cast<size_t>(i)];
  }
}

void Engine::major_outputs(double t) {
  for (size_t b : run_order_) {
    if (b >= loop_unit_) {
      solve_loop(b - loop_unit_, t, true);
      continue;
    }
    Context::Slot& s = c_.slot(b);
    if (s.discrete && !hit(s, t)) continue;
    // A discrete output that jumps at a hit after t = 0 is a discontinuity in what the continuous blocks
    // read: a multistep solver's history (CVODE's) no longer fits it and must restart, as at a breakpoint.
    // (dopri5 and the fixed-step solvers start every step afresh; their restart does nothing.)
    const bool watch = s.discrete && started_ && !info_.fixed_step;
    if (watch) copy_outputs(b, held_before_.data());
    s.io.t = t;
    s.io.t_major = t;
    s.io.major = true;
    c_.block(b).outputs(s.io);
    s.io.major = false;
    if (watch && outputs_differ(b, held_before_.data())) restart_ = true;
  }
}

void Engine::copy_outputs(size_t b, double* to) const {
  const BlockIo& io = c_.slot(b).io;
  for (size_t i = 0; i < c_.block(b).output_ports().size(); ++i)
    to = std::copy_n(io.out_[i], io.out_w_[i], to);
}

bool Engine::outputs_differ(size_t b, const double* from) const {
  const BlockIo& io = c_.slot(b).io;
  for (size_t i = 0; i < c_.block(b).output_ports().size(); ++i) {
    const size_t n = static_cast<size_t>(io.out_w_[i]);
    if (std::memcmp(io.out_[i], from, n * sizeof(double)) != 0) return true;
    from += n;
  }
  return false;
}

void Engine::solve_loop(size_t k, double t, bool major) {
  LoopSolver& solver = c_.loop(k);
  const auto run = [&] {
    for (size_t b : d_.loops()[k].blocks) {
      Context::Slot& s = c_.slot(b);
      s.io.t = t;
      s.io.t_major = major ? t : t_;
      s.io.major = major;
      c_.block(b).outputs(s.io);
      s.io.major = false;
    }
  };
  solver.solve(c_.signals().data(), t, run);
}

bool Engine::major(double t, bool force_row) {
  t_ = t;
  const bool row = opt_.record && (force_row || t >= log_grid_.at(next_log_) - tol_);
  // The last major step is always complete: the run's final outputs stay in the Context.
  if (lean_majors_ && started_ && !row && t < s_.t_end - tol_) {
    if (!check_finite_states()) {
      fail_nonfinite(t);
      return false;
    }
    return !budget_exceeded(t);
  }
  major_outputs(t);
  if (!groups_.empty()) major_groups(t);
  if (!started_) {  // t = 0: blocks may take their initial states from their inputs (Block::start)
    started_ = true;
    bool changed = false;
    for (const OrderEntry& e : order_) {  // once per block: not again at a LateOutputs entry
      if (e.phase != Phase::LateOutputs) changed = c_.block(e.block).start(c_.slot(e.block).io) || changed;
    }
    if (changed) major_outputs(t);
    surfaces(g_ref_);
  } else if (info_.fixed_step && !zc_blocks_.empty()) {
    // A fixed-step solver does not locate crossings: it handles at each major step those that happened
    // since the last one, as Simulink's fixed-step solvers do.
    surfaces(g_new_);
    if (crossed(g_ref_, g_new_)) {
      bool ok = true;
      if (handle_events(t, ok)) major_outputs(t);
      if (!ok) return false;
      surfaces(g_new_);
    }
    std::swap(g_ref_, g_new_);
  }
  if (!check_finite(t)) return false;
  if (row && !log_row(t)) return false;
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
  for (size_t b : every_major_) c_.block(b).update(c_.slot(b).io);
  if (!groups_.empty()) finish_triggers();
  return !budget_exceeded(t);
}

bool Engine::log_row(double t) {
  if (!c_.record(t)) {  // a scope's writer thread could not write (disk full): the run stops here
    std::string scope;
    const std::string why = c_.stream_error(&scope);
    fail(why + " (the run stopped at t=" + format_number(t) + ")", scope);
    return false;
  }
  while (log_grid_.at(next_log_) <= t + tol_) ++next_log_;
  if (opt_.monitor != nullptr && !opt_.monitor->keep_going(c_, t)) {
    fail("stopped by its monitor at t=" + format_number(t), "");
    result_.stopped = true;
    return false;
  }
  return true;
}

double Engine::next_hit_after(double t, bool* breakpoint) const {
  double next = s_.t_end;
  for (size_t b : discrete_) {
    const auto& s = c_.slot(b);
    next = std::min(next, s.offset + static_cast<double>(s.hit) * s.period);
  }
  while (bp_ < breakpoints_.size() && breakpoints_[bp_] <= t + tol_) ++bp_;
  const bool bp = bp_ < breakpoints_.size() && breakpoints_[bp_] <= next;
  if (bp) next = breakpoints_[bp_];
  if (breakpoint != nullptr) *breakpoint = bp;
  return next;
}

// ---- faults ----
namespace {
// Every major step scans the states and the live blocks' outputs, so this is written to vectorise: no early
// exit, and one comparison that a NaN fails as well as a value past the limit (|NaN| <= limit is false).
bool all_within(const double* p, size_t n, double limit) {
  bool ok = true;
  for (size_t i = 0; i < n; ++i) ok &= std::abs(p[i]) <= limit;
  return ok;
}
}  // namespace

bool Engine::check_finite_states() const {
  return all_within(c_.x().data(), c_.x().size(), s_.max_magnitude);
}

bool Engine::check_finite(double t) {
  // Fast path: everything finite.
  const double limit = s_.max_magnitude;
  bool finite = check_finite_states();
  for (const auto& [begin, size] : scanned_)
    finite = finite && all_within(c_.signals().data() + begin, size, limit);
  if (finite) return true;
  fail_nonfinite(t);
  return false;
}

void Engine::fail_nonfinite(double t) {
  // A block that said why it failed names itself; then a state that went bad names its block; otherwise the
  // first block in execution order whose output is bad (everything after it may only have inherited the
  // NaN). An algebraic loop that could not be solved comes first: it made its outputs NaN itself.
  for (size_t k = 0; k < d_.loops().size(); ++k) {
    if (c_.loop(k).failed()) {
      const std::string& name = d_.block(d_.loops()[k].blocks.front()).name;
      return fail(block_prefix(name) + c_.loop(k).message(), name);
    }
  }
  for (size_t b = 0; b < c_.num_blocks(); ++b) {
    if (const char* why = c_.slot(b).fault) {
      const std::string& name = d_.block(b).name;
      std::string reason = why;
      if (const size_t at = reason.find("{}"); at != std::string::npos)
        reason.replace(at, 2, format_number(c_.slot(b).fault_value));
      return fail(block_prefix(name) + reason + " at t=" + format_number(t), name);
    }
  }
  for (size_t b = 0; b < c_.num_blocks(); ++b) {
    const auto& s = c_.slot(b);
    const auto nx = static_cast<size_t>(s.io.nx_);
    if (!all_within(s.io.x_, nx, s_.max_magnitude)) return fail_block(b, s.io.x_, nx, t, "state");
  }
  for (const OrderEntry& e : order_) {
    const auto& s = c_.slot(e.block);
    const double* out = c_.signals().data() + s.out_begin;
    if (!all_within(out, s.out_size, s_.max_magnitude))
      return fail_block(e.block, out, s.out_size, t, "output");
  }
  for (size_t b : stateful_) {
    const auto& s = c_.slot(b);
    const auto nx = static_cast<size_t>(s.io.nx_);
    if (!all_within(s.io.xdot_, nx, s_.max_magnitude))
      return fail_block(b, s.io.xdot_, nx, t, "state derivative");
  }
  fail("the solution became NaN or Inf at t=" + format_number(t), "");
}

void Engine::fail_block(size_t b, const double* p, size_t n, double t, const char* what) {
  bool nan = false, inf = false;
  double past = 0;  // the first finite value past max_magnitude
  for (size_t i = 0; i < n; ++i) {
    nan = nan || std::isnan(p[i]);
    inf = inf || std::isinf(p[i]);
    if (past == 0 && std::isfinite(p[i]) && std::abs(p[i]) > s_.max_magnitude) past = p[i];
  }
  const std::string& name = d_.block(b).name;
  if (nan || inf) {
    fail("block '" + name + "' produced " + (nan ? "NaN" : "Inf") + " at t=" + format_number(t) +
             " (in its " + what + ")",
         name);
    return;
  }
  fail("block '" + name + "' reached " + format_number(past) + " at t=" + format_number(t) + " (in its " +
           what + "), past solver.max_magnitude=" + format_number(s_.max_magnitude) +
           ": the diagram diverges there (an unstable loop or discretisation, a gain of the wrong sign); "
           "raise "
           "max_magnitude if such values are meant",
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

namespace {
// Under a fixed-step solver every sample hit must be a step: each period and offset a multiple of dt.
// `timing(b)` is block b's sample time in the run being checked.
template <class Timing>
void check_sample_grid(const Diagram& diagram, const SolverSpec& solver, Timing timing) {
  validate_solver(solver);
  const SolverInfo* s = find_solver(solver.method);
  if (s == nullptr || !s->fixed_step) return;
  for (size_t b = 0; b < diagram.blocks().size(); ++b) {
    const auto& st = diagram.block(b).sample_time;
    if (!st) continue;
    const BlockTiming run = timing(b);
    for (double v : {run.period, run.offset}) {
      const double r = v / solver.dt;
      if (std::abs(r - std::round(r)) > 1e-6) {
        throw InputError(st->loc,
                         block_prefix(diagram.block(b).name) + "sample time " + format_number(v) +
                             " is not a multiple of the solver step dt=" + format_number(solver.dt),
                         {"fixed-step solvers need discrete periods and offsets that are multiples of dt; "
                          "change dt or use a variable-step solver (dopri5, bdf, adams), which lands on "
                          "every sample hit"});
      }
    }
  }
}
}  // namespace

void check_solver(const Diagram& diagram, const SolverSpec& solver) {
  check_sample_grid(diagram, solver, [&](size_t b) {
    const CompiledBlock& cb = diagram.compiled(b);
    return BlockTiming{cb.period, cb.offset};
  });
}

RunResult simulate(Context& ctx, const SolverSpec& solver, const RunOptions& options) {
  // The run's own sample times: its parameters may differ from the compiled ones (sample_time: $Ts).
  check_sample_grid(ctx.diagram(), solver, [&](size_t b) {
    const Context::Slot& slot = ctx.slot(b);
    return BlockTiming{slot.period, slot.offset};
  });
  const SolverInfo* s = find_solver(solver.method);
  if (s == nullptr) throw std::logic_error("no solver '" + solver.method + "'");  // validate_solver said ok
  Engine engine(ctx, solver, *s, options);
  RunResult r;
  try {
    r = engine.run();
  } catch (...) {
    ctx.close_streams();  // joins the writer thread on every path
    throw;
  }
  ctx.close_streams();
  if (const ScopeLogThread* logs = ctx.log_thread()) r.log_waits = logs->waits();
  // The last rows are written when the streams close: an error there fails the run too.
  std::string scope;
  if (const std::string why = ctx.stream_error(&scope); !why.empty() && r.message.find(why) == std::string::npos) {
    const std::string when = why + " (writing the last rows at t=" + format_number(r.t) + ")";
    r.message = r.ok ? when : r.message + "; " + when;
    if (r.ok) r.block = scope;
    r.ok = false;
  }
  return r;
}

}  // namespace blocksim
