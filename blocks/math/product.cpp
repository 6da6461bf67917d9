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

  // Each factor's partial is the product of the other factors, so that a zero factor gives no 0/0: for
  // y = p/v the partial in v is -p/v^2 with p the rest. A zero divisor gives Inf, as outputs() does.
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    if (divide_.size() == 1) {
      const auto u = io.in(0);
      auto dy = d.dy_du(0, 0);
      double all = 1;
      for (double v : u) all *= v;
      for (size_t j = 0; j < u.size(); ++j) {
        double rest = 1;
        for (size_t k = 0; k < u.size(); ++k) {
          if (k != j) rest *= u[k];
        }
        dy(0, static_cast<Eigen::Index>(j)) = divide_[0] ? -rest / (all * all) : rest;
      }
      return;
    }
    const size_t n = static_cast<size_t>(io.out(0).size());
    const auto factor = [&](size_t i, size_t j) {
      const auto u = io.in(static_cast<int>(i));
      return u.size() == 1 ? u[0] : u[j];
    };
    for (size_t i = 0; i < divide_.size(); ++i) {
      auto dy = d.dy_du(0, static_cast<int>(i));
      const bool broadcast = io.in(static_cast<int>(i)).size() == 1;
      for (size_t j = 0; j < n; ++j) {
        double rest = 1;
        for (size_t k = 0; k < divide_.size(); ++k) {
          if (k != i) rest = divide_[k] ? rest / factor(k, j) : rest * factor(k, j);
        }
        const double v = factor(i, j);
        const auto row = static_cast<Eigen::Index>(j), col = broadcast ? 0 : row;
        dy(row, col) = divide_[i] ? -rest / (v * v) : rest;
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
