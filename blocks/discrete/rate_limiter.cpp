// y[k] = y[k-1] + clamp(u[k] - y[k-1], falling T, rising T), y[-1] = y0: limits the slew rate of a signal.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

// Simulink's Rate Limiter reads the previous output and the time since it; a block here may not keep either
// in itself (outputs() is const and may run at solver stages). So this is its discrete-time form: the last
// output is the discrete state, the time since it is the block's own sample period T.
class RateLimiter final : public Block {
 public:
  explicit RateLimiter(const Params& p) {
    const int n = width_fixed_by(p, {"rising", "falling", "y0"});
    add_input("u", n,
              {"signal to limit",
               "inherited (or the length of rising/falling/y0)"});  // direct feedthrough: y[k] reads u[k]
    add_output("y", n, {"u with its rate of change limited", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    const int n = out[0];
    require_input_width(p, in[0], n,
                        "the output has width " + std::to_string(n) + " (from rising, falling or y0)");
    rising_ = broadcast(p, "rising", n, "the signal width");
    falling_ = broadcast(p, "falling", n, "the signal width");
    y0_ = broadcast(p, "y0", n, "the signal width");
    set_states(0, n);
  }

  void initialize(const BlockIo& io) const override { std::copy(y0_.begin(), y0_.end(), io.z().begin()); }

  void outputs(const BlockIo& io) const override { limited(io, io.out(0)); }
  // The same expression as outputs(), on the same input: the state is bit for bit the output of this hit.
  void update(const BlockIo& io) const override { limited(io, io.z()); }

 private:
  // z (the output of the previous hit) moved towards u by at most rising T up and |falling| T down.
  void limited(const BlockIo& io, std::span<double> y) const {
    const auto u = io.in(0);
    const auto z = io.z();
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      y[i] = z[i] + std::clamp(u[i] - z[i], falling_(k) * io.period, rising_(k) * io.period);
    }
  }

  Eigen::VectorXd rising_, falling_, y0_;
};

}  // namespace

BlockInfo rate_limiter_info() {
  return {
      .type = "rate_limiter",
      .doc = R"(Rate limiter, discrete form of Simulink's Rate Limiter: at each sample hit k, y[k] = y[k-1]
          + clamp(u[k] - y[k-1], falling T, rising T) with T the block's sample_time, so the output moves
          at most rising (up) or |falling| (down) units per second and follows u exactly once it has caught
          up. y[-1] = y0: the first hit is already limited relative to y0. Needs a block-level sample_time;
          direct feedthrough.)",
      .params =
          {param("rising", ParamType::Vector, "1",
                 "largest rate of increase, units/s (>= 0; a number, or one per component)")
               .at_least(0),
           param(
               "falling", ParamType::Vector, "-1",
               "largest rate of decrease, units/s, as a negative rate (<= 0; a number, or one per component)")
               .at_most(0),
           param("y0", ParamType::Vector, "0",
                 "output before the first hit, the one the first hit is limited from")},
      .sample_time = SampleTime::Discrete,
      .example = "{rising: 2, falling: -2}",
      .make = factory<RateLimiter>};
}

}  // namespace blocksim
