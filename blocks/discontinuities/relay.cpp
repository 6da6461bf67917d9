// relay: on/off with hysteresis, elementwise (Simulink's Relay).
#include "blocks/framework/registry.hpp"

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

constexpr double kOff = 0, kOn = 1;

class Relay final : public Block {
 public:
  explicit Relay(const Params& /*p*/) {
    add_input("u", kInherit, {"signal that switches the relay"});
    add_output("y", kInherit, {"on_value while on, off_value while off", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    const int n = in[0];
    on_point_ = broadcast(p, "on_point", n, "the input width");
    off_point_ = broadcast(p, "off_point", n, "the input width");
    on_value_ = broadcast(p, "on_value", n, "the input width");
    off_value_ = broadcast(p, "off_value", n, "the input width");
    for (int i = 0; i < n; ++i) {
      if (off_point_(i) > on_point_(i)) p.fail("off_point", "is above on_point (it must be <= on_point)");
    }
    set_modes(n);
    // One surface per component whose meaning follows the mode (u - on_point while off, u - off_point
    // while on): it can only rise while off and only fall while on, so Either counts no false switch.
    set_zero_crossings(std::vector<Crossing>(static_cast<size_t>(n), Crossing::Either));
  }

  // The switch is decided at major steps only (the relay's state is its mode); the on test comes first, so
  // with on_point == off_point the relay is on at u == on_point, and the first major step (t = 0, mode off)
  // turns it on exactly when u >= on_point.
  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    const auto u = io.in(0);
    const auto m = io.mode();
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      if (io.major) {
        if (u[i] >= on_point_(k)) {
          m[i] = kOn;
        } else if (u[i] <= off_point_(k)) {
          m[i] = kOff;
        }
      }
      y[i] = m[i] == kOn ? on_value_(k) : off_value_(k);
    }
  }

  // The output is the held mode's value: no input moves it inside a step.
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& /*io*/, Partials& /*d*/) const override {}

  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    const auto u = io.in(0);
    const auto m = io.mode();
    for (size_t i = 0; i < u.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      g[i] = u[i] - (m[i] == kOn ? off_point_(k) : on_point_(k));
    }
  }

  // A located crossing switches the component even if the time found is a rounding short of the point:
  // the major step that follows then holds the new state (u is between the points), rather than undoing it
  // and leaving the engine to find the same crossing again.
  bool event(const BlockIo& io, Fired fired) const override {
    const auto m = io.mode();
    for (size_t i = 0; i < m.size(); ++i) {
      if (fired[i] > 0 && m[i] == kOff) m[i] = kOn;
      if (fired[i] < 0 && m[i] == kOn) m[i] = kOff;
    }
    return false;
  }

 private:
  Eigen::VectorXd on_point_, off_point_, on_value_, off_value_;
};

}  // namespace

BlockInfo relay_info() {
  return {
      .type = "relay",
      .doc = R"(Relay with hysteresis, per component (Simulink's Relay): it switches on when u >= on_point,
              off when u <= off_point, and holds its state in between; y is on_value while on and off_value
              while off. At t = 0 it is on if u >= on_point, else off. on_point == off_point makes a
              threshold switch. The state changes at major steps and events only, so y is constant inside a
              solver step. Zero crossing per component: u - on_point while off, u - off_point while on, so
              a solver that locates events lands on each switch. Mode per component: 1 on, 0 off.)",
      .params =
          {param("on_point", ParamType::Vector, "0", "switch-on point (a number, or one per component)"),
           param("off_point", ParamType::Vector, "0",
                 "switch-off point, <= on_point (a number, or one per component)"),
           param("on_value", ParamType::Vector, "1", "output while on (a number, or one per component)"),
           param("off_value", ParamType::Vector, "0", "output while off (a number, or one per component)")},
      .sample_time = SampleTime::Inherited,
      .example = "{on_point: 0.5, off_point: -0.5, on_value: 1, off_value: -1}",
      .make = factory<Relay>};
}

}  // namespace blocksim
