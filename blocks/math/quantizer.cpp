// y = q round(u / q), elementwise, halves rounded away from zero.
#include "blocks/framework/registry.hpp"

#include <cmath>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class Quantizer final : public Block {
 public:
  explicit Quantizer(const Params& p) {
    // Checked here, not in finalize(), so a bad interval is reported even in a diagram that fails to wire.
    for (double q : p.vector("q")) {
      if (!(q > 0) || !std::isfinite(q)) p.fail("q", "must be > 0 and finite");
    }
    add_input("u", kInherit, {"signal to quantize"});
    add_output("y", kInherit, {"u rounded to the nearest multiple of q", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    q_ = broadcast(p, "q", in[0], "the input width");
  }

  // std::round rounds halves away from zero (Simulink's Quantizer does the same), so the quantizer is odd:
  // y(-u) = -y(u), and an encoder reading symmetric about 0 stays symmetric.
  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    const auto u = io.in(0);
    for (size_t i = 0; i < y.size(); ++i) {
      const double q = q_(static_cast<Eigen::Index>(i));
      y[i] = q * std::round(u[i] / q);
    }
  }

 private:
  Eigen::VectorXd q_;
};

}  // namespace

BlockInfo quantizer_info() {
  return {.type = "quantizer",
          .doc = R"(Quantizer: y = q round(u/q) for each component, so the output is a whole multiple of
              the interval q (an encoder's or an ADC's resolution). Halves round away from zero (0.5 q ->
              q, -0.5 q -> -q), as Simulink's Quantizer block. No state: its sample time is that of its
              input.)",
          .params = {required_param("q", ParamType::Vector,
                                    "quantization interval, > 0 (a number, or one per component)")},
          .sample_time = SampleTime::Inherited,
          .example = "{q: 0.001}",
          .make = factory<Quantizer>};
}

}  // namespace blocksim
