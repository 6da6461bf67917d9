// y = piecewise-linear interpolation of the table (x, y) at u, elementwise; clipped or extrapolated ends.
#include "blocks/framework/registry.hpp"

#include <string>

#include "blocks/math/breakpoints.hpp"

namespace blocksim {

namespace {

class Lookup1d final : public Block {
 public:
  explicit Lookup1d(const Params& p) : x_(read_breakpoints(p, "x")), y_(p.vector("y")) {
    if (y_.size() != x_.size()) {
      p.fail("y", "has " + std::to_string(y_.size()) + " values but x has " + std::to_string(x_.size()) +
                      " breakpoints (give one value per breakpoint)");
    }
    const std::string& e = p.string("extrapolate");
    if (e != "clip" && e != "linear") p.fail("extrapolate", "must be 'clip' or 'linear', not '" + e + "'");
    linear_ = e == "linear";
    add_input("u", kInherit, {"points to look up"});
    add_output("y", kInherit, {"the interpolated table value at each component of u", "width of u"});
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    const auto u = io.in(0);
    for (size_t i = 0; i < y.size(); ++i) y[i] = at(u[i]);
  }

 private:
  double at(double u) const {
    const Eigen::Index n = x_.size();
    if (!linear_) {  // clip: the end values hold outside [x_1, x_n]
      if (u <= x_(0)) return y_(0);
      if (u >= x_(n - 1)) return y_(n - 1);
    }
    // Outside the table the end segments are extended (linear).
    const Eigen::Index j = segment(x_, u);
    const double s = fraction(x_, j, u);
    return y_(j) + s * (y_(j + 1) - y_(j));
  }

  Eigen::VectorXd x_, y_;
  bool linear_ = false;
};

}  // namespace

BlockInfo lookup_1d_info() {
  return {
      .type = "lookup_1d",
      .doc = R"(1-D lookup table: y = the piecewise-linear interpolation of the points (x_i, y_i) at u, for
          each component of u with the same table. Outside [x_1, x_n] the end values hold (extrapolate:
          clip, Simulink's 'Clip') or the first/last segment is extended (extrapolate: linear). No state:
          its sample time is that of its input.)",
      .params = {required_param("x", ParamType::Vector, "breakpoints, strictly increasing (at least two)"),
                 required_param("y", ParamType::Vector, "table values, one per breakpoint"),
                 param("extrapolate", ParamType::String, "clip",
                       "'clip' (hold the end values) or 'linear' (extend the end segments)")},
      .sample_time = SampleTime::Inherited,
      .example = "{x: [0, 1, 2], y: [0, 1, 4], extrapolate: clip}",
      .make = factory<Lookup1d>};
}

}  // namespace blocksim
