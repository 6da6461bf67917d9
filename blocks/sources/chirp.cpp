// Linear frequency sweep y = sin(2 pi (f0 t + (f1 - f0) t^2 / (2 T))), as Simulink's Chirp Signal.
#include "blocks/framework/registry.hpp"

#include <cmath>
#include <numbers>

namespace blocksim {

namespace {

class Chirp final : public Block {
 public:
  explicit Chirp(const Params& p)
      : f0_(p.real("f0")), f1_(p.real("f1")), target_time_(p.real("target_time")) {
    if (!(target_time_ > 0)) {
      p.fail("target_time", "must be > 0: it is the time at which the frequency reaches f1");
    }
    rate_ = (f1_ - f0_) / target_time_;
    add_output("y", 1, {"the swept sine"});
  }

  void outputs(const BlockIo& io) const override {
    const double t = io.t;
    io.out(0)[0] = std::sin(2 * std::numbers::pi * (f0_ * t + 0.5 * rate_ * t * t));
  }

 private:
  double f0_, f1_, target_time_;
  double rate_;  // df/dt in Hz/s
};

}  // namespace

BlockInfo chirp_info() {
  return {.type = "chirp",
          .doc = R"(Linear chirp, as Simulink's Chirp Signal: y = sin(2 pi (f0 t + (f1 - f0) t^2 /
              (2 target_time))), whose instantaneous frequency f0 + (f1 - f0) t / target_time goes from f0
              at t = 0 to f1 at target_time and goes on changing at the same rate after it.)",
          .params = {param("f0", ParamType::Real, "0.1", "frequency at t = 0, in Hz").at_least(0),
                     param("f1", ParamType::Real, "1", "frequency at target_time, in Hz").at_least(0),
                     param("target_time", ParamType::Real, "100",
                           "time at which the frequency is f1, in s (> 0)")},
          .sample_time = SampleTime::Continuous,
          .example = "{f0: 0.1, f1: 10, target_time: 20}",
          .make = factory<Chirp>};
}

}  // namespace blocksim
