// Coulomb and viscous friction on a mass, with true sticking: while stuck the friction cancels the applied
// force exactly (up to the static limit), so the mass does not creep.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "blocks/discontinuities/stick_slip.hpp"

namespace blocksim {

namespace {

using namespace stick_slip;

class CoulombFriction final : public Block {
 public:
  explicit CoulombFriction(const Params& p)
      : fc_(p.real("fc")),
        fs_(p.has("fs") ? p.real("fs") : fc_),
        viscous_(p.real("viscous")),
        v_stick_(p.real("v_stick")) {
    if (fs_ < fc_) p.fail("fs", "is below fc (the static limit must be at least the kinetic level)");
    add_input("v", kInherit, {"velocity of the mass"});
    add_input("f", kInherit, {"the force applied to the mass other than friction", "width of v"});
    add_output("friction", kInherit, {"the friction force on the mass (add it to f)", "width of v"});
    add_output("stuck", kInherit,
               {"1 while stuck, else 0: drive the velocity integrator's level reset (x0 0) with it",
                "width of v"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    if (in[0] != in[1]) {
      p.fail_block(p.block_prefix() + "inputs v and f have widths " + std::to_string(in[0]) + " and " +
                   std::to_string(in[1]) + " (they must be equal)");
    }
    n_ = out[0];
    set_modes(n_);
    std::vector<Crossing> dirs;
    for (int i = 0; i < n_; ++i) dirs.insert(dirs.end(), std::begin(kDirections), std::end(kDirections));
    set_zero_crossings(std::move(dirs));
  }

  void initialize(const BlockIo& io) const override {
    for (double& m : io.mode()) m = kUndecided;
  }

  // At a major step the mode is decided from the inputs: every major step under a fixed-step solver, only
  // the first one under a solver that locates events (its events decide it from then on, at the exact
  // times v reaches zero and |f| reaches fs).
  void outputs(const BlockIo& io) const override {
    const auto v = io.in(0), f = io.in(1);
    auto fr = io.out(0), st = io.out(1);
    auto m = io.mode();
    for (size_t i = 0; i < fr.size(); ++i) {
      double mode = m[i];
      if (io.major && (!io.locates_events || mode == kUndecided))
        mode = m[i] = decide(mode, v[i], f[i], v_stick_, limits());
      if (mode == kUndecided) mode = decide(mode, v[i], f[i], v_stick_, limits());
      if (mode == kStuck) {
        fr[i] = -std::clamp(f[i], -fs_, fs_);
        st[i] = 1;
      } else {
        fr[i] = -mode * fc_ - viscous_ * v[i];
        st[i] = 0;
      }
    }
  }

  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    const auto v = io.in(0), f = io.in(1);
    const auto m = io.mode();
    for (size_t i = 0, k = 0; i < v.size(); ++i, k += 3)
      surfaces(io.locates_events, m[i], v[i], f[i], limits(), &g[k]);
  }

  // v reached zero: stick if the static limit holds the applied force, else slip the other way; |f| reached
  // fs: break away in the direction of f (stick_slip::after).
  bool event(const BlockIo& io, Fired fired) const override {
    if (!io.locates_events) return false;
    const auto f = io.in(1);
    auto m = io.mode();
    bool changed = false;
    for (size_t i = 0, k = 0; i < m.size(); ++i, k += 3) {
      const Change c = change(m[i], fired, k);
      if (c == Change::None) continue;
      m[i] = after(c, m[i], f[i], limits());
      changed = true;
    }
    return changed;
  }

 private:
  Limits limits() const { return {-fs_, fs_}; }

  double fc_, fs_, viscous_, v_stick_;
  int n_ = 0;
};

}  // namespace

BlockInfo coulomb_friction_info() {
  return {
      .type = "coulomb_friction",
      .doc = R"(Coulomb and viscous friction on a mass, with true sticking (a Karnopp-style model with
          modes). Inputs, in order: v (velocity), f (the applied force other than friction); outputs:
          friction (the force friction exerts on the mass: add it to f), stuck (1 while stuck). Elementwise
          over the width of v. Slipping with v > 0 the friction is -fc - viscous*v, with v < 0 it is +fc -
          viscous*v; stuck it is -f (clamped to [-fs, fs]), so the net force on the mass is exactly 0. Under a
          solver that locates events (dopri5, bdf, adams) the mode changes at located events: slipping, v reaching 0
          sticks when |f| <= fs and else reverses; stuck, |f| reaching fs breaks away in the direction of f.
          Under euler and rk4 the mode is decided at each major step instead: a speed at most v_stick, or a
          velocity that reversed since the last major step, sticks when |f| <= fs, which keeps the mass from
          chattering around v = 0; v_stick also decides the first mode under any solver. Holding the mass
          exactly at rest: an event-located stop leaves the velocity at ~1e-13, not 0, and this block cannot
          set another block's state; so wire its stuck output to the velocity integrator's reset (reset:
          level, x0: 0). That integrator sets v to exactly 0 when stuck becomes 1 and holds it there (dv/dt
          = 0, and v = 0 again after each step) until the break-away, so the mass stops where the event put it
          and stays there. Without that wiring the net force is still exactly 0 and the mass creeps at the
          ~1e-13 velocity left at the stop.)",
      .params = {required_param("fc", ParamType::Real, "Coulomb (kinetic) friction level").at_least(0),
                 param("fs", ParamType::Real, "", "static friction limit, at least fc (default: fc)").at_least(0),
                 param("viscous", ParamType::Real, "0", "viscous friction coefficient").at_least(0),
                 param("v_stick", ParamType::Real, "1e-6",
                       "speed at or below which a major step may stick (the first mode; every major step "
                       "under euler and rk4)")
                     .at_least(0)},
      .sample_time = SampleTime::Continuous,
      .example = "{fc: 1, fs: 1.2, viscous: 0.1, v_stick: 1.0e-6}",
      .make = factory<CoulombFriction>};
}

}  // namespace blocksim
