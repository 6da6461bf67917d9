// y = x, xdot = u, x(0) = x0; optionally limited to [lower, upper] (Simulink's limited integrator), with an
// external reset, an external initial condition and a state port.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "blocks/math/broadcast.hpp"
#include "util/input_error.hpp"

namespace blocksim {

namespace {

enum class ResetKind { None, Rising, Falling, Either, Level };

// Spelled as the YAML writes them, in the order of ResetKind.
const std::vector<std::string>& reset_kinds() {
  static const std::vector<std::string> kinds = {"none", "rising", "falling", "either", "level"};
  return kinds;
}

ResetKind reset_kind(const Params& p) {
  const std::string& s = p.string("reset");
  const auto& kinds = reset_kinds();
  for (size_t i = 0; i < kinds.size(); ++i) {
    if (s == kinds[i]) return static_cast<ResetKind>(i);
  }
  InputError err(p.loc("reset"), "block '" + p.block_name() +
                                     "', parameter 'reset': must be one of none, "
                                     "rising, falling, either, level, not '" +
                                     s + "'");
  const std::string guess = closest_match(s, kinds);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  throw err;
}

bool external_x0(const Params& p) {
  const std::string& s = p.string("x0_source");
  if (s == "internal") return false;
  if (s == "external") return true;
  p.fail("x0_source", "must be 'internal' or 'external', not '" + s + "'");
}

// The smallest normal double: a stand-in for "zero, counted on the other side" in the surfaces below, small
// enough that no signal a user wires is between it and zero.
constexpr double kTiny = std::numeric_limits<double>::min();

// The edge surface of a reset signal r: r itself, except that r == 0 counts as below zero. Its Rising
// crossings are then r going from <= 0 to > 0 and its Falling ones r going from > 0 to <= 0 (Simulink's
// rising and falling resets), in the engine's terms (Rising: from < 0 to >= 0).
double edge_surface(double r) {
  return r > 0 ? r : std::min(r, -kTiny);
}
// The level surface: above zero exactly while r is nonzero.
double level_surface(double r) {
  return r != 0 ? std::abs(r) : -kTiny;
}

// Modes of a component of a limited integrator whose solver locates events.
constexpr double kFree = 0, kAtUpper = 1, kAtLower = -1;

class Integrator final : public Block {
 public:
  explicit Integrator(const Params& p)
      : limited_(p.has("lower") || p.has("upper")),
        reset_(reset_kind(p)),
        external_x0_(external_x0(p)),
        state_port_(p.boolean("state_port")) {
    // A list in x0 or the limits fixes the width; that also settles widths around feedback loops.
    const int n = width_fixed_by(p, {"x0", "lower", "upper"});
    add_input("u", n,
              {"the rate of change (no direct feedthrough)", "inherited (or the length of x0/limits)"},
              /*feedthrough=*/false);
    if (reset_ != ResetKind::None) {
      in_reset_ = add_input("reset", kInherit,
                            {"reset signal (no direct feedthrough): the state returns to the initial "
                             "condition at its edges (reset: rising, falling, either) or while it is "
                             "nonzero (level)",
                             "1 (resets every component) or width of u"},
                            /*feedthrough=*/false);
    }
    if (external_x0_) {
      in_x0_ = add_input(
          "x0", kInherit,
          {"initial condition (no direct feedthrough), read at t = 0 and at each reset", "1 or width of u"},
          /*feedthrough=*/false);
    }
    add_output("y", n, {"the integral", "width of u"});
    if (state_port_) {
      out_state_ = add_output(
          "state", n, {"the state; at a reset (its left limit) the value before the reset", "width of u"},
          /*feedthrough=*/false);
    }
  }

  // Only u (or an x0 input wider than one) sizes the state: a reset signal of width 1 resets every component.
  void infer_widths(std::span<const int> in, std::span<int> out) const override {
    int w = in[0];
    if (in_x0_ >= 0 && in[static_cast<size_t>(in_x0_)] > 1) w = std::max(w, in[static_cast<size_t>(in_x0_)]);
    for (size_t i = 0; i < out.size(); ++i) {
      out[i] = output_ports()[i].width != kInherit ? output_ports()[i].width : std::max(out[i], w);
    }
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    const int n = out[0];
    s_ = integrator_state(p, in[0], n);
    n_ = n;
    if (in_reset_ >= 0) {
      wr_ = side_input_width(p, in[static_cast<size_t>(in_reset_)], "reset", n);
    }
    if (in_x0_ >= 0) wx0_ = side_input_width(p, in[static_cast<size_t>(in_x0_)], "x0", n);
    set_states(n, 0);
    std::vector<Crossing> dirs;
    const Crossing reset_dir = reset_ == ResetKind::Rising    ? Crossing::Rising
                               : reset_ == ResetKind::Falling ? Crossing::Falling
                                                              : Crossing::Either;
    for (int j = 0; j < wr_; ++j) dirs.push_back(reset_dir);
    if (limited_) {
      for (int i = 0; i < n; ++i) {
        dirs.push_back(Crossing::Rising);   // x - upper, while free
        dirs.push_back(Crossing::Falling);  // x - lower, while free
        dirs.push_back(Crossing::Either);   // u, while held at a limit
      }
      set_modes(n);
    }
    set_zero_crossings(std::move(dirs));
  }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    std::copy(s_.x0.begin(), s_.x0.end(), x.begin());
    for (double& m : io.mode()) m = kFree;
  }

  bool start(const BlockIo& io) const override {
    auto x = io.x_mut();
    bool changed = false;
    if (external_x0_) {
      for (int i = 0; i < n_; ++i) x[idx(i)] = x0_at(io, i);
      changed = true;
    }
    if (reset_ == ResetKind::Level) {
      const auto r = io.in(in_reset_);
      for (int j = 0; j < wr_; ++j) {
        if (r[idx(j)] != 0) changed = reset_channel(io, j) || changed;
      }
    }
    // A state that starts on a limit with the input pushing outward starts held: its limit surface is 0
    // there and would never cross.
    if (limited_ && io.locates_events) {
      const auto u = io.in(0);
      auto m = io.mode();
      for (int i = 0; i < n_; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        if (x[idx(i)] >= s_.upper(k) && u[idx(i)] > 0) m[idx(i)] = kAtUpper;
        if (x[idx(i)] <= s_.lower(k) && u[idx(i)] < 0) m[idx(i)] = kAtLower;
      }
    }
    return changed;
  }

  // A solver stage may overshoot a limit before constrain() runs: the output is clamped so downstream
  // blocks never see a value outside the limits.
  void outputs(const BlockIo& io) const override {
    const auto x = io.x();
    auto y = io.out(0);
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      y[i] = limited_ ? std::clamp(x[i], s_.lower(k), s_.upper(k)) : x[i];
    }
    if (out_state_ >= 0) {
      auto s = io.out(out_state_);
      std::copy(x.begin(), x.end(), s.begin());
    }
  }

  // Simulink's limited integrator: at a limit, an input pushing further out is ignored (the state holds);
  // an input pulling back in integrates normally. The same formula holds a component that an event set
  // exactly on a limit: its xdot is 0 while the input pushes outward and turns into u, continuously, as
  // the input turns back. A level reset holds the state while its signal is nonzero.
  void derivatives(const BlockIo& io) const override {
    const auto x = io.x();
    const auto u = io.in(0);
    auto xdot = io.xdot();
    for (size_t i = 0; i < xdot.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      if (reset_ == ResetKind::Level && level_held(io, static_cast<int>(i))) {
        xdot[i] = 0.0;
        continue;
      }
      const bool held = (x[i] >= s_.upper(k) && u[i] > 0) || (x[i] <= s_.lower(k) && u[i] < 0);
      xdot[i] = held ? 0.0 : u[i];
    }
  }

  // y = clamp(x) has slope 1 on [lower, upper] and 0 outside; xdot = u has slope 0 where the state is held
  // (at a limit with u pushing outward, or a level reset on). The reset and x0 inputs enter only at resets.
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    const auto x = io.x();
    const auto u = io.in(0);
    auto dy = d.dy_dx(0);
    auto du = d.dxdot_du(0);
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double xi = x[idx(i)], ui = u[idx(i)];
      dy(k, k) = !limited_ || (xi >= s_.lower(k) && xi <= s_.upper(k)) ? 1.0 : 0.0;
      const bool held = (reset_ == ResetKind::Level && level_held(io, i)) || (xi >= s_.upper(k) && ui > 0) ||
                        (xi <= s_.lower(k) && ui < 0);
      du(k, k) = held ? 0.0 : 1.0;
    }
    if (out_state_ >= 0) d.dy_dx(out_state_).setIdentity();
  }

  // Surfaces, in order: one per reset channel; then per component, with limits, x - upper and x - lower
  // while free and u while held. An inactive surface is a constant that never crosses; so are the limit
  // surfaces under a fixed-step solver, which keeps the limits as constrain() has always kept them.
  // A component counts as held only while its state is on the limit: one that left it without its
  // release being located (another block's event turned its input in the same instant: the bouncing
  // ball's position) is watched as free at once.
  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    size_t k = 0;
    if (in_reset_ >= 0) {
      const auto r = io.in(in_reset_);
      for (int j = 0; j < wr_; ++j) {
        g[k++] = reset_ == ResetKind::Level ? level_surface(r[idx(j)]) : edge_surface(r[idx(j)]);
      }
    }
    if (!limited_) return;
    const auto x = io.x();
    const auto u = io.in(0);
    for (int i = 0; i < n_; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      const bool free = !io.locates_events || !held_on_limit(io, i);
      const bool watch = io.locates_events && free;
      g[k++] = watch && std::isfinite(s_.upper(e)) ? x[idx(i)] - s_.upper(e) : -1.0;
      g[k++] = watch && std::isfinite(s_.lower(e)) ? x[idx(i)] - s_.lower(e) : 1.0;
      g[k++] = free ? 1.0 : u[idx(i)];
    }
  }

  // A reset sets the state to the initial condition (the x0 input as computed at the left limit, where an
  // x0 that reads the state port sees the state before the reset). A located limit sets the state exactly
  // on it and holds it (the mode) while the input pushes outward; the input's sign change releases it.
  // Returns true when a state or a mode changed.
  bool event(const BlockIo& io, Fired fired) const override {
    bool changed = false;
    size_t k = 0;
    for (int j = 0; j < wr_; ++j, ++k) {
      if (resets(fired[k])) changed = reset_channel(io, j) || changed;
    }
    if (!limited_ || !io.locates_events) return changed;
    auto x = io.x_mut();
    auto m = io.mode();
    const auto u = io.in(0);
    for (int i = 0; i < n_; ++i, k += 3) {
      const auto e = static_cast<Eigen::Index>(i);
      if (reset_fired(fired, i)) continue;  // the reset wins: the state starts again from x0, free
      double& mi = m[idx(i)];
      if (fired[k] > 0) {
        x[idx(i)] = s_.upper(e);
        mi = u[idx(i)] > 0 ? kAtUpper : kFree;
        changed = true;
      } else if (fired[k + 1] < 0) {
        x[idx(i)] = s_.lower(e);
        mi = u[idx(i)] < 0 ? kAtLower : kFree;
        changed = true;
      } else if ((mi == kAtUpper && fired[k + 2] < 0) || (mi == kAtLower && fired[k + 2] > 0)) {
        mi = kFree;
        changed = true;
      }
    }
    return changed;
  }

  // Keeps the state inside the limits, and at the initial condition while a level reset is nonzero (so it
  // holds there even where the engine saw the signal change only at a major step, or where another block's
  // event, not a crossing of this block's surface, turned the signal on).
  void constrain(const BlockIo& io) const override {
    if (reset_ == ResetKind::Level) {
      auto x = io.x_mut();
      for (int i = 0; i < n_; ++i) {
        if (level_held(io, i)) x[idx(i)] = x0_at(io, i);
      }
    }
    if (!limited_) return;
    auto x = io.x_mut();
    for (size_t i = 0; i < x.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      x[i] = std::clamp(x[i], s_.lower(k), s_.upper(k));
    }
    // A hold whose state has left the limit is over (see zero_crossings).
    if (!io.locates_events) return;
    for (int i = 0; i < n_; ++i) {
      if (!held_on_limit(io, i)) io.mode()[idx(i)] = kFree;
    }
  }

 private:
  static size_t idx(int i) { return static_cast<size_t>(i); }

  // The width of the reset or x0 input: 1 or n; an unwired one (the harness; the compiler refuses it first)
  // is refused here too.
  static int side_input_width(const Params& p, int w, const std::string& port, int n) {
    if (w == 0) {
      p.fail_block(p.block_prefix() + "input '" + port + "' is not connected (" +
                   (port == "x0" ? "x0_source: external" : "reset: " + p.string("reset")) + " needs it)");
    }
    if (w != 1 && w != n) {
      p.fail_block(p.block_prefix() + "input '" + port + "' has width " + std::to_string(w) +
                   " but must be 1 or " + std::to_string(n) + " (the width of u)");
    }
    return w;
  }

  // Whether a crossing of a reset surface in direction f resets, for this reset kind (the engine reports
  // crossings in the declared direction only; a level reset resets as its signal becomes nonzero).
  bool resets(signed char f) const {
    switch (reset_) {
      case ResetKind::Rising:
      case ResetKind::Level:
        return f > 0;
      case ResetKind::Falling:
        return f < 0;
      case ResetKind::Either:
        return f != 0;
      case ResetKind::None:
        break;
    }
    return false;
  }
  // The reset channel of component i (one channel resets every component).
  int channel(int i) const { return wr_ == 1 ? 0 : i; }
  bool reset_fired(Fired fired, int i) const { return wr_ > 0 && resets(fired[idx(channel(i))]); }
  bool level_held(const BlockIo& io, int i) const {
    return reset_ == ResetKind::Level && io.in(in_reset_)[idx(channel(i))] != 0;
  }

  bool held_on_limit(const BlockIo& io, int i) const {
    const auto k = static_cast<Eigen::Index>(i);
    const double m = io.mode()[idx(i)], x = io.x()[idx(i)];
    return (m == kAtUpper && x >= s_.upper(k)) || (m == kAtLower && x <= s_.lower(k));
  }

  // The initial condition of component i: the parameter, or the x0 input kept inside the limits.
  double x0_at(const BlockIo& io, int i) const {
    const auto k = static_cast<Eigen::Index>(i);
    if (!external_x0_) return s_.x0(k);
    return std::clamp(io.in(in_x0_)[idx(wx0_ == 1 ? 0 : i)], s_.lower(k), s_.upper(k));
  }
  // Sets the components of reset channel j to the initial condition, free of the limits. Returns true.
  bool reset_channel(const BlockIo& io, int j) const {
    auto x = io.x_mut();
    const int first = wr_ == 1 ? 0 : j, last = wr_ == 1 ? n_ : j + 1;
    for (int i = first; i < last; ++i) {
      x[idx(i)] = x0_at(io, i);
      if (limited_) io.mode()[idx(i)] = kFree;
    }
    return true;
  }

  bool limited_;
  ResetKind reset_;
  bool external_x0_;
  bool state_port_;
  int in_reset_ = -1, in_x0_ = -1, out_state_ = -1;
  int n_ = 0, wr_ = 0, wx0_ = 0;
  IntegratorState s_;
};

}  // namespace

BlockInfo integrator_info() {
  std::vector<ParamSpec> params = integrator_params();
  params.push_back(param("reset", ParamType::String, "none",
                         "external reset: none, rising, falling, either or level (adds the input 'reset')"));
  params.push_back(param("x0_source", ParamType::String, "internal",
                         "internal (the parameter x0) or external (adds the input 'x0')"));
  params.push_back(param("state_port", ParamType::Bool, "false", "adds the output 'state'"));
  return {.type = "integrator",
          .doc = R"(Integrator y = x, dx/dt = u, x(0) = x0 (Simulink's Integrator). Ports, in order: inputs
              u, then reset (with reset other than none), then x0 (with x0_source: external); outputs y, then
              state (with state_port: true). None of the inputs is direct feedthrough. With lower and/or
              upper it is a limited integrator: the state stays inside [lower, upper], and while it sits on
              a limit an input pushing outward is ignored; under a solver that locates events (dopri5, bdf, adams) the
              time the state reaches a limit is located, the state is set exactly on it and held (dx/dt = 0)
              until the input's sign change is located; under euler and rk4 the limits are kept after each
              step as a clamp. reset: at an edge of the reset signal the state returns to the initial
              condition: rising (from <= 0 to > 0), falling (from > 0 to <= 0), either; level: the state is
              set to the initial condition when the signal becomes nonzero and held there (dx/dt = 0, and
              set again after each step) while it stays nonzero; as the signal returns to zero the state
              integrates on from there (Simulink's level also resets at that instant, to the same value
              unless an external x0 moved since the last step). A reset signal of width 1 resets every
              component. x0_source: external reads the initial condition from the input x0 at t = 0 and at
              each reset (kept inside the limits; the parameter x0, the state before t = 0, must still lie
              within them). The state output is the state itself; at a reset the
              engine computes the outputs at the left limit (the state before the reset) and the event reads
              x0 there, so x0 = -e * state is the bouncing ball's legal loop. Single numbers apply to every
              component; lists fix the width.)",
          .params = std::move(params),
          .sample_time = SampleTime::Continuous,
          .example = "{x0: 0, lower: -1, upper: 1, reset: rising, x0_source: external, state_port: true}",
          .make = factory<Integrator>};
}

}  // namespace blocksim
