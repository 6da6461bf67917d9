// Forward-Euler accumulator: y[k] = x[k], x[k+1] = x[k] + T u[k]; optionally limited to [lower, upper].
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class DiscreteIntegrator final : public Block {
 public:
  explicit DiscreteIntegrator(const Params& p) {
    const int n = width_fixed_by(p, {"x0", "lower", "upper"});
    add_input("u", n,
              {"rate to accumulate (no direct feedthrough)", "inherited (or the length of x0/limits)"},
              /*feedthrough=*/false);  // forward Euler: y[k] does not read u[k]
    add_output("y", n, {"the accumulated state x[k]", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    const int n = out[0];
    s_ = integrator_state(p, in[0], n);
    set_states(0, n);
  }

  void initialize(const BlockIo& io) const override { std::copy(s_.x0.begin(), s_.x0.end(), io.z().begin()); }

  // At each hit: outputs() gives x[k], then update() steps to x[k+1] with the period T of this block.
  void outputs(const BlockIo& io) const override {
    const auto z = io.z();
    std::copy(z.begin(), z.end(), io.out(0).begin());
  }
  void update(const BlockIo& io) const override {
    const auto u = io.in(0);
    auto z = io.z();
    for (size_t i = 0; i < z.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      z[i] = std::clamp(z[i] + io.period * u[i], s_.lower(k), s_.upper(k));
    }
  }

 private:
  IntegratorState s_;
};

}  // namespace

BlockInfo discrete_integrator_info() {
  return {.type = "discrete_integrator",
          .doc = R"(Discrete-time integrator, forward Euler: y[k] = x[k], x[k+1] = x[k] + T u[k] with T the
              block's sample_time, x[0] = x0. With lower and/or upper the state is clamped to [lower,
              upper] after each step. Needs a block-level sample_time; no direct feedthrough.)",
          .params = integrator_params(),
          .sample_time = SampleTime::Discrete,
          .example = "{x0: 0, upper: 1}",
          .make = factory<DiscreteIntegrator>};
}

}  // namespace blocksim
