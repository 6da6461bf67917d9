// Elementwise product and quotient of its inputs: ops "*/" gives y = u1 / u2.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/elementwise.hpp"

namespace blocksim {

namespace {

class Product final : public ElementwiseBlock {
 public:
  explicit Product(const Params& p) : ElementwiseBlock(p, "ops", "*/", "operation", "the product") {
    for (char c : ops()) divide_.push_back(c == '/');
  }

  // Division by zero gives ±Inf or NaN, which the simulator reports with this block's name.
  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    if (divide_.size() == 1) {
      double prod = 1;
      for (double v : io.in(0)) prod *= v;
      y[0] = divide_[0] ? 1.0 / prod : prod;
      return;
    }
    std::fill(y.begin(), y.end(), 1.0);
    for (size_t i = 0; i < divide_.size(); ++i) {
      const auto u = io.in(static_cast<int>(i));
      for (size_t j = 0; j < y.size(); ++j) {
        const double v = u.size() == 1 ? u[0] : u[j];
        y[j] = divide_[i] ? y[j] / v : y[j] * v;
      }
    }
  }

 private:
  std::vector<bool> divide_;
};

}  // namespace

BlockInfo product_info() {
  return {.type = "product",
          .doc = R"(Elementwise product: ops "**" gives y = u1 .* u2, "*/" gives y = u1 ./ u2; inputs of
              width 1 are broadcast to the widest input. With a single op the block has one input u and
              outputs the product of its components ('*') or its reciprocal ('/'), width 1, as Simulink
              does.)",
          .params = {param("ops", ParamType::String, "'**'",
                           "one '*' (multiply) or '/' (divide) per input u1…un")},
          .sample_time = SampleTime::Inherited,
          .example = "{ops: '*/'}",
          .make = factory<Product>};
}

}  // namespace blocksim
