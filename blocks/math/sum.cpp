// y = ±u1 ±u2 … with one sign per input, from the `signs` string.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/elementwise.hpp"

namespace blocksim {

namespace {

class Sum final : public ElementwiseBlock {
 public:
  explicit Sum(const Params& p) : ElementwiseBlock(p, "signs", "+-", "sign", "the signed sum") {
    for (char c : ops()) sign_.push_back(c == '+' ? 1.0 : -1.0);
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    if (sign_.size() == 1) {
      double s = 0;
      for (double v : io.in(0)) s += v;
      y[0] = sign_[0] * s;
      return;
    }
    std::fill(y.begin(), y.end(), 0.0);
    for (size_t i = 0; i < sign_.size(); ++i) {
      const auto u = io.in(static_cast<int>(i));
      const double s = sign_[i];
      if (u.size() == 1) {
        for (double& v : y) v += s * u[0];
      } else {
        for (size_t j = 0; j < y.size(); ++j) y[j] += s * u[j];
      }
    }
  }

  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    if (sign_.size() == 1) {
      d.dy_du(0, 0).setConstant(sign_[0]);
      return;
    }
    for (size_t i = 0; i < sign_.size(); ++i) {
      auto dy = d.dy_du(0, static_cast<int>(i));
      if (io.in(static_cast<int>(i)).size() == 1) {
        dy.col(0).setConstant(sign_[i]);  // a broadcast input reaches every component
      } else {
        dy.diagonal().setConstant(sign_[i]);
      }
    }
  }

 private:
  std::vector<double> sign_;
};

}  // namespace

BlockInfo sum_info() {
  return {.type = "sum",
          .doc = R"(Sum of its inputs with signs: signs "+-+" gives y = u1 - u2 + u3. Inputs of width 1 are
              broadcast to the widest input. With a single sign the block has one input u and outputs the
              signed sum of its components (width 1), as Simulink does. '|' in signs is ignored (a spacer,
              as in Simulink).)",
          .params = {param("signs", ParamType::String, "'++'", "one '+' or '-' per input u1…un")},
          .sample_time = SampleTime::Inherited,
          .example = "{signs: '+-+'}",
          .make = factory<Sum>};
}

}  // namespace blocksim
