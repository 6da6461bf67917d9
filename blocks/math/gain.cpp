// y = k*u: k a number, a list (elementwise) or a matrix (y = K u, output width rows(K)).
#include "blocks/framework/registry.hpp"

#include <string>

namespace blocksim {

namespace {

class Gain final : public Block {
 public:
  enum class Mode { Scalar, Elementwise, Matrix };

  explicit Gain(const Params& p) {
    const Value& v = p.value("k");
    if (v.kind != Value::Kind::Numbers) p.fail("k", "expected numbers");
    k_ = v.numbers;
    if (k_.size() == 0) p.fail("k", "needs at least one number");
    // A list of lists is a matrix even when it is 1x1 or one row: the user asked for y = K u.
    mode_ = v.is_matrix ? Mode::Matrix : (k_.size() == 1 ? Mode::Scalar : Mode::Elementwise);
    const int out_width = mode_ == Mode::Scalar ? kInherit : static_cast<int>(k_.rows());
    add_input("u", kInherit, {"signal to scale", "inherited (cols(K) for a matrix)"});
    add_output("y", out_width, {"k*u", "width of u, length of k, or rows(K)"});
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    const int n = in[0];
    if (mode_ == Mode::Matrix && n != k_.cols()) {
      p.fail_block(p.block_prefix() + "gain k is " + std::to_string(k_.rows()) + "x" +
                   std::to_string(k_.cols()) + " but input u has width " + std::to_string(n));
    }
    if (mode_ == Mode::Elementwise && n != 1 && n != k_.rows()) {
      p.fail_block(p.block_prefix() + "gain k has " + std::to_string(k_.rows()) +
                   " components but input u has width " + std::to_string(n) + " (give 1 or " +
                   std::to_string(k_.rows()) + ")");
    }
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.vout(0);
    const auto u = io.vin(0);
    switch (mode_) {
      case Mode::Scalar:
        y = k_(0, 0) * u;
        break;
      case Mode::Elementwise:
        if (u.size() == 1) {
          y = k_.col(0) * u(0);  // a scalar input is spread over the components of k
        } else {
          y = k_.col(0).cwiseProduct(u);
        }
        break;
      case Mode::Matrix:
        y.noalias() = k_ * u;
        break;
    }
  }

  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    auto dy = d.dy_du(0, 0);
    switch (mode_) {
      case Mode::Scalar:
        dy.diagonal().setConstant(k_(0, 0));
        break;
      case Mode::Elementwise:
        if (io.in(0).size() == 1) {
          dy.col(0) = k_.col(0);
        } else {
          dy.diagonal() = k_.col(0);
        }
        break;
      case Mode::Matrix:
        dy = k_;
        break;
    }
  }

 private:
  Eigen::MatrixXd k_;
  Mode mode_ = Mode::Scalar;
};

}  // namespace

BlockInfo gain_info() {
  return {.type = "gain",
          .doc = R"(Gain y = k*u. A number scales every component; a list multiplies elementwise (a scalar
              input is spread over its components); a list of lists is a matrix K and gives y = K u with
              output width rows(K).)",
          .params = {param("k", ParamType::Matrix, "1",
                           "the gain: number, list (elementwise) or list of lists (matrix)")},
          .sample_time = SampleTime::Inherited,
          .example = "{k: 2.5}",
          .make = factory<Gain>};
}

}  // namespace blocksim
