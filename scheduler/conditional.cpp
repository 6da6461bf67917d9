// Enabled and triggered subsystems: the control block, and the engine's part. The engine runs the blocks of
// a disabled (or untriggered) subsystem nowhere: at a major step it first computes the outputs with the
// subsystems as they were, then reads each control block's inputs; where a subsystem's state changed it
// applies the transition (states or outputs reset, derivatives zeroed) and computes the outputs again. The
// execution lists (order, stage order, ...) are filtered copies of the full ones, rebuilt only at those
// transitions, so the step loop does no per-block test and a diagram without such subsystems runs as before.
#include "scheduler/conditional.hpp"

#include <algorithm>

#include "scheduler/engine.hpp"

namespace blocksim {

namespace {

class SubsystemControl final : public Block {
 public:
  explicit SubsystemControl(const Params& p) {
    const std::string& trigger = p.string("trigger");
    if (p.boolean("enable")) {
      add_input("enable", 1, {"the subsystem runs while this is > 0"});
      dirs_.push_back(Crossing::Either);
    }
    if (trigger != "none") {
      add_input("trigger", 1, {"the subsystem runs once at each of its edges"});
      dirs_.push_back(trigger == "rising"    ? Crossing::Rising
                      : trigger == "falling" ? Crossing::Falling
                                             : Crossing::Either);
    }
  }
  void finalize(std::span<int> /*in*/, std::span<const int> /*out*/, const Params& /*p*/) override {
    set_zero_crossings(dirs_);
  }
  void outputs(const BlockIo& /*io*/) const override {}
  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    for (size_t i = 0; i < g.size(); ++i) g[i] = io.in(static_cast<int>(i))[0];
  }

 private:
  std::vector<Crossing> dirs_;
};

}  // namespace

const BlockInfo& subsystem_control_info() {
  static const BlockInfo info{
      .type = "subsystem control",
      .kind = "structure",
      .doc = "the enable and trigger inputs of a subsystem",
      .params = {param("enable", ParamType::Bool, "false", "has an enable input"),
                 param("trigger", ParamType::String, "none", "rising, falling, either or none")},
      .example = "{enable: true, trigger: rising}",
      .make = factory<SubsystemControl>};
  return info;
}

// ---- the engine's part ----

void Engine::set_up_groups() {
  const auto& groups = d_.groups();
  if (groups.empty()) return;
  const size_t n = c_.num_blocks();
  groups_.assign(groups.size(), {});
  block_on_.assign(n, 1);
  group_of_.assign(n, -1);
  for (size_t b = 0; b < n; ++b) {
    const int g = d_.block(b).group;
    group_of_[b] = g;
    if (g >= 0) groups_[static_cast<size_t>(g)].members.push_back(b);
  }
  all_ = {order_,       stage_order_, zc_order_, stateful_, discrete_,
          every_major_, run_order_,   run_stage_, run_zc_,   run_held_};
}

void Engine::start_groups() {
  if (groups_.empty()) return;
  for (size_t g = 0; g < groups_.size(); ++g) {
    GroupRun& run = groups_[g];
    run.enabled = run.running = run.trigger_high = false;
    run.last_run = 0;
    for (const auto& [offset, width] : d_.groups()[g].outport_signals)
      std::fill_n(c_.signals().begin() + static_cast<std::ptrdiff_t>(offset), width, 0.0);
  }
  refilter();
}

void Engine::refilter() {
  for (size_t b = 0; b < block_on_.size(); ++b)
    block_on_[b] = group_of_[b] < 0 || groups_[static_cast<size_t>(group_of_[b])].running ? 1 : 0;
  const auto keep = [&](const std::vector<size_t>& all, std::vector<size_t>& on) {
    on.clear();  // its capacity is that of `all`: no allocation
    for (size_t b : all)
      if (block_on_[b]) on.push_back(b);
  };
  const auto keep_entries = [&](const std::vector<OrderEntry>& all, std::vector<OrderEntry>& on) {
    on.clear();
    for (const OrderEntry& e : all)
      if (block_on_[e.block]) on.push_back(e);
  };
  keep_entries(all_.order, order_);
  keep_entries(all_.stage, stage_order_);
  keep_entries(all_.zc, zc_order_);
  keep(all_.stateful, stateful_);
  keep(all_.discrete, discrete_);
  keep(all_.every_major, every_major_);
  // The lists as run hold an algebraic loop as one unit (loop_unit_ + k): it runs whenever its lists do.
  const auto keep_units = [&](const std::vector<size_t>& all, std::vector<size_t>& on) {
    on.clear();
    for (size_t u : all)
      if (u >= loop_unit_ || block_on_[u]) on.push_back(u);
  };
  keep_units(all_.run_order, run_order_);
  keep_units(all_.run_stage, run_stage_);
  keep_units(all_.run_zc, run_zc_);
  keep_units(all_.run_held, run_held_);
}

void Engine::major_groups(double t) {
  // A subsystem that turned on computes, in the second pass, the enable of one nested in it: its state is
  // decided again until nothing changes (each pass settles at least one more level of nesting).
  bool again = update_groups(t, true);
  for (size_t pass = 0; again; ++pass) {
    major_outputs(t);
    again = pass < groups_.size() && update_groups(t, false);
  }
}

bool Engine::update_groups(double t, bool edges) {
  const auto& groups = d_.groups();
  bool changed = false;
  for (size_t g = 0; g < groups.size(); ++g) {
    const ExecGroup& spec = groups[g];
    GroupRun& run = groups_[g];
    if (spec.trigger && !edges) continue;  // an edge is taken once per major step
    const BlockIo& control = c_.slot(spec.control).io;
    const bool parent_on = spec.parent < 0 || groups_[static_cast<size_t>(spec.parent)].enabled;
    const bool enabled = parent_on && (!spec.enable || control.in(0)[0] > 0);
    bool edge = false;
    if (spec.trigger) {
      const bool high = control.in(spec.enable ? 1 : 0)[0] > 0;
      // No edge at t = 0: the trigger's state there is where it starts from.
      edge = started_ && high != run.trigger_high &&
             (spec.edge == Crossing::Either || (spec.edge == Crossing::Rising) == high);
      run.trigger_high = high;
    }
    const bool running = enabled && (!spec.trigger || edge);
    if (enabled != run.enabled) {
      for (size_t b : run.members) {
        Context::Slot& s = c_.slot(b);
        if (enabled) {
          if (spec.reset_states) c_.block(b).initialize(s.io);
          // A sampled block resumes at its next hit, not with the ones it missed.
          if (s.discrete)
            while (s.offset + static_cast<double>(s.hit) * s.period < t - tol_) ++s.hit;
        } else {
          std::fill_n(s.io.xdot_, s.io.nx_, 0.0);  // its states hold
        }
      }
      if (!enabled && spec.reset_outputs) {
        for (const auto& [offset, width] : spec.outport_signals)
          std::fill_n(c_.signals().begin() + static_cast<std::ptrdiff_t>(offset), width, 0.0);
      }
      run.enabled = enabled;
    }
    if (running && spec.trigger) {
      for (size_t b : run.members) c_.slot(b).io.period = t - run.last_run;  // a discrete integrator's step
      run.last_run = t;
    }
    if (running != run.running) run.running = running, changed = true;
  }
  if (changed) refilter(), restart_ = true;
  return changed;
}

void Engine::finish_triggers() {
  bool changed = false;
  const auto& groups = d_.groups();
  for (size_t g = 0; g < groups.size(); ++g) {
    GroupRun& run = groups_[g];
    if (!groups[g].trigger || !run.running) continue;
    for (size_t b : run.members) {
      if (live_[b] && c_.slot(b).io.nz_ > 0) c_.block(b).update(c_.slot(b).io);
    }
    run.running = false;
    changed = true;
  }
  if (changed) refilter();
}

}  // namespace blocksim
