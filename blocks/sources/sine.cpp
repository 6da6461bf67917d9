// y = amplitude * sin(frequency * t + phase) + bias.
#include "blocks/framework/registry.hpp"

#include <cmath>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class Sine final : public Block {
 public:
  explicit Sine(const Params& p) {
    const int n = broadcast_common(
        p, {{"amplitude", &amplitude_}, {"frequency", &frequency_}, {"phase", &phase_}, {"bias", &bias_}});
    add_output("y", n, {"the sine wave", "widest of the parameters"});
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      y[i] = amplitude_(k) * std::sin(frequency_(k) * io.t + phase_(k)) + bias_(k);
    }
  }

 private:
  Eigen::VectorXd amplitude_, frequency_, phase_, bias_;
};

}  // namespace

BlockInfo sine_info() {
  return {.type = "sine",
          .doc = R"(Sine wave: y = amplitude*sin(frequency*t + phase) + bias. Parameters may be lists (one
              wave per output component).)",
          .params = {param("amplitude", ParamType::Vector, "1", "peak deviation from bias"),
                     param("frequency", ParamType::Vector, "1", "angular frequency in rad/s"),
                     param("phase", ParamType::Vector, "0", "phase at t = 0, in rad"),
                     param("bias", ParamType::Vector, "0", "offset added to the wave")},
          .sample_time = SampleTime::Continuous,
          .example = "{amplitude: 1, frequency: 0.5}",
          .make = factory<Sine>};
}

}  // namespace blocksim
