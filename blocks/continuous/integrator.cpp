// y = x, xdot = u, x(0) = x0; optionally limited to [lower, upper] (Simulink's limited integrator).
#include "blocks/framework/registry.hpp"

#include <algorithm>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class Integrator final : public Block {
 public:
  explicit Integrator(const Params& p) : limited_(p.has("lower") || p.has("upper")) {
    // A list in x0 or the limits fixes the width; that also settles widths around feedback loops.
    const int n = width_fixed_by(p, {"x0", "lower", "upper"});
    add_input("u", n,
              {"the rate of change (no direct feedthrough)", "inherited (or the length of x0/limits)"},
              /*feedthrough=*/false);
    add_output("y", n, {"the integral", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    const int n = out[0];
    s_ = integrator_state(p, in[0], n);
    set_states(n, 0);
  }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    std::copy(s_.x0.begin(), s_.x0.end(), x.begin());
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
  }

  // Simulink's limited integrator: at a limit, an input pushing further out is ignored (the state holds);
  // an input pulling back in integrates normally.
  void derivatives(const BlockIo& io) const override {
    const auto x = io.x();
    const auto u = io.in(0);
    auto xdot = io.xdot();
    for (size_t i = 0; i < xdot.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const bool held = (x[i] >= s_.upper(k) && u[i] > 0) || (x[i] <= s_.lower(k) && u[i] < 0);
      xdot[i] = held ? 0.0 : u[i];
    }
  }

  void constrain(const BlockIo& io) const override {
    if (!limited_) return;
    auto x = io.x_mut();
    for (size_t i = 0; i < x.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      x[i] = std::clamp(x[i], s_.lower(k), s_.upper(k));
    }
  }

 private:
  bool limited_;
  IntegratorState s_;
};

}  // namespace

BlockInfo integrator_info() {
  return {.type = "integrator",
          .doc = R"(Integrator y = x, dx/dt = u, x(0) = x0. With lower and/or upper it is a limited
              integrator (Simulink semantics): the state stays inside [lower, upper], and while it sits on
              a limit an input pushing outward is ignored. Single numbers apply to every component; lists
              fix the width.)",
          .params = integrator_params(),
          .sample_time = SampleTime::Continuous,
          .example = "{x0: 0, lower: -1, upper: 1}",
          .make = factory<Integrator>};
}

}  // namespace blocksim
