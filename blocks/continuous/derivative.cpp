// Filtered derivative s/(tau s + 1): y = (u - x)/tau, x' = (u - x)/tau.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class Derivative final : public Block {
 public:
  explicit Derivative(const Params& p) : tau_(p.real("tau")) {
    if (!(tau_ > 0)) p.fail("tau", "must be > 0");
    const int n = width_fixed_by(p, {"x0"});
    add_input("u", n, {"signal to differentiate", "inherited"});
    add_output("y", n, {"filtered du/dt", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    x0_ = broadcast(p, "x0", in[0], "the input width");
    set_states(in[0], 0);
  }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    std::copy(x0_.begin(), x0_.end(), x.begin());
  }

  // x follows u with time constant tau (a first-order lag); u - x is then tau times the lag's rate, so
  // y = (u - x)/tau is the derivative of u seen through the filter 1/(tau s + 1).
  void outputs(const BlockIo& io) const override { io.vout(0) = (io.vin(0) - io.vx()) / tau_; }
  void derivatives(const BlockIo& io) const override { io.vxdot() = (io.vin(0) - io.vx()) / tau_; }

 private:
  double tau_;
  Eigen::VectorXd x0_;
};

}  // namespace

BlockInfo derivative_info() {
  return {.type = "derivative",
          .doc = R"(Filtered derivative, transfer function s/(tau s + 1) per component: y = (u - x)/tau,
              dx/dt = (u - x)/tau. It approaches du/dt for time scales much longer than tau. Start with x0
              = u(0) to avoid an initial kick of u(0)/tau.)",
          .params = {required_param("tau", ParamType::Real, "filter time constant in s (> 0)"),
                     param("x0", ParamType::Vector, "0",
                           "initial filter state (the output starts at (u(0) - x0)/tau)")},
          .sample_time = SampleTime::Continuous,
          .example = "{tau: 0.01}",
          .make = factory<Derivative>};
}

}  // namespace blocksim
