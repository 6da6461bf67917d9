// Band-limited white noise (Simulink's block of that name): a new Gaussian sample at each sample hit, with
// variance `variance / sample_time`.
#include "blocks/framework/registry.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include "blocks/sources/counter_rng.hpp"

namespace blocksim {

namespace {

class Noise final : public Block {
 public:
  explicit Noise(const Params& p)
      : variance_(p.vector("variance")), key_(rng_key(static_cast<uint64_t>(p.integer("seed")))) {
    if (variance_.size() == 0) p.fail("variance", "needs at least one number");
    add_output("y", static_cast<int>(variance_.size()), {"the noise samples", "length of variance"});
    set_states(0, 1);  // z[0]: index of the current sample (exact as a double up to 2^53 samples)
  }

  // z = 0: the stream starts over whenever the Context is reset.
  void initialize(const BlockIo& io) const override { io.z()[0] = 0; }

  // At a hit: sample number z[0]. Held by the simulator until the next hit.
  void outputs(const BlockIo& io) const override {
    const auto sample = static_cast<uint64_t>(io.z()[0]);
    auto y = io.out(0);
    const auto n = static_cast<uint64_t>(y.size());
    for (uint64_t j = 0; j < n; ++j) {
      // Component j of sample k uses counters 2c and 2c+1 with c = k*n + j: independent streams per
      // component.
      const uint64_t c = sample * n + j;
      const double u1 = uniform_draw(key_, 2 * c);
      const double u2 = uniform_draw(key_, 2 * c + 1);
      const double gauss =
          std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);  // Box–Muller
      // Simulink's Band-Limited White Noise: variance is the noise power (PSD height), the samples have
      // variance power/Ts, so that the integral of the noise over time T has variance power*T for any Ts.
      y[j] = std::sqrt(variance_(static_cast<Eigen::Index>(j)) / io.period) * gauss;
    }
  }

  void update(const BlockIo& io) const override { io.z()[0] += 1; }

 private:
  Eigen::VectorXd variance_;
  uint64_t key_;  // the seed, mixed so that neighbouring seeds give unrelated streams
};

}  // namespace

BlockInfo noise_info() {
  return {
      .type = "noise",
      .doc = R"(Band-limited white noise, as Simulink's block of that name: at each sample hit a new
          Gaussian sample with mean 0 and variance variance/sample_time, held until the next hit. So
          `variance` is the noise power (height of the power spectral density) and the noise integrated
          over a time T has variance variance*T whatever the sample time. Reproducible: the stream depends
          only on seed and the sample index, and restarts when the run is reset.)",
      .params = {param("variance", ParamType::Vector, "0.1",
                       "noise power (PSD height); samples have variance variance/sample_time. A list gives "
                       "one independent noise per component")
                     .at_least(0),
                 param("seed", ParamType::Integer, "23341",
                       "random seed: the same seed gives the same samples")
                     .at_least(0)},
      .sample_time = SampleTime::Discrete,
      .example = "{variance: 0.01, seed: 1}",
      .make = factory<Noise>};
}

}  // namespace blocksim
