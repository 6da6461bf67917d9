// d[k] = (u[k] - u[k-1]) / T, d[0] = 0, optionally low-passed: y[k] = a y[k-1] + (1 - a) d[k], a =
// exp(-T/tau).
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

// Discrete state, n = signal width: z[0..n) u[k-1], z[n..2n) y[k-1], z[2n] 1 once the first hit is done.
// The flag is state, not a member, so a reset Context starts again without a difference kick.
class DiscreteDerivative final : public Block {
 public:
  explicit DiscreteDerivative(const Params& p) {
    const int n = width_fixed_by(p, {"tau"});
    add_input("u", n,
              {"signal to differentiate (an angle, say)",
               "inherited (or the length of tau)"});  // direct feedthrough: y[k] reads u[k]
    add_output("y", n, {"its rate of change per second, filtered if tau > 0", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    n_ = out[0];
    require_input_width(p, in[0], n_, "tau has " + std::to_string(n_) + " components");
    tau_ = broadcast(p, "tau", n_, "the signal width");
    set_states(0, 2 * n_ + 1);
  }

  // The filter's pole a = exp(-T/tau) per component, computed once here: this is the hook that sees the run's
  // period T, called once per Context after finalize (a tuned tau rebuilds the block, a tuned sample_time
  // gives a new period). a = exp(-T/tau) puts the pole where the continuous lag 1/(tau s + 1) has it after
  // sampling at T (pole matching), so the filter keeps its time constant at any T/tau, is stable for every
  // tau > 0 (0 < a < 1; forward Euler, a = 1 - T/tau, goes unstable for T > 2 tau) and has unit DC gain, so a
  // constant velocity is passed exactly. Every period is stable: nothing to refuse.
  void check_period(double period, const Params& /*p*/) const override {
    a_.resize(n_);
    for (Eigen::Index i = 0; i < n_; ++i) a_(i) = tau_(i) > 0 ? std::exp(-period / tau_(i)) : 0.0;
  }

  void outputs(const BlockIo& io) const override { estimate(io, io.out(0)); }

  void update(const BlockIo& io) const override {
    auto z = io.z();
    estimate(io, z.subspan(static_cast<size_t>(n_), static_cast<size_t>(n_)));  // y[k] -> y[k-1]
    const auto u = io.in(0);
    std::copy(u.begin(), u.end(), z.begin());
    z[2 * static_cast<size_t>(n_)] = 1;
  }

 private:
  // y[k] from u[k] and the state of the previous hit. Before the first hit there is no u[k-1]: taking
  // u[-1] = u[0] makes d[0] = 0, so an encoder that starts at a non-zero angle gives no velocity spike.
  void estimate(const BlockIo& io, std::span<double> y) const {
    const auto u = io.in(0);
    const auto z = io.z();
    const bool first = z[2 * static_cast<size_t>(n_)] == 0;
    for (size_t i = 0; i < y.size(); ++i) {
      const double d = first ? 0.0 : (u[i] - z[i]) / io.period;
      // d[k] enters at k, not k-1: no extra sample of lag.
      const double a = a_(static_cast<Eigen::Index>(i));
      y[i] = a * z[static_cast<size_t>(n_) + i] + (1 - a) * d;
    }
  }

  int n_ = 0;
  Eigen::VectorXd tau_;
  mutable Eigen::VectorXd a_;  // exp(-T/tau), 0 where tau = 0 (y = d); set by check_period
};

}  // namespace

BlockInfo discrete_derivative_info() {
  return {
      .type = "discrete_derivative",
      .doc = R"(Discrete derivative, the velocity estimate of a sampled controller (encoder angle -> rate):
          at each sample hit k the backward difference d[k] = (u[k] - u[k-1]) / T with T the block's
          sample_time, d[0] = 0 (u[-1] = u[0], so a non-zero initial value gives no kick), then, if tau >
          0, the first-order low-pass y[k] = a y[k-1] + (1 - a) d[k], a = exp(-T/tau), y[-1] = 0: the
          sampled pole of 1/(tau s + 1), stable and with unit DC gain for every T/tau. tau = 0: y = d.
          Needs a block-level sample_time; direct feedthrough.)",
      .params = {param("tau", ParamType::Vector, "0",
                       "time constant of the low-pass in s (0 = no filter; a number, or one per component)")
                     .at_least(0)},
      .sample_time = SampleTime::Discrete,
      .example = "{tau: 0.01}",
      .make = factory<DiscreteDerivative>};
}

}  // namespace blocksim
