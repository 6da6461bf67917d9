// y = table interpolated at (u1, u2) over row and column breakpoints, elementwise.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/breakpoints.hpp"
#include "blocks/math/port_widths.hpp"

namespace blocksim {

namespace {

enum class Interp { Linear, Nearest, Flat };

class Lookup2d final : public Block {
 public:
  explicit Lookup2d(const Params& p)
      : rows_(read_breakpoints(p, "rows")), cols_(read_breakpoints(p, "cols")), table_(p.matrix("table")) {
    if (table_.rows() != rows_.size() || table_.cols() != cols_.size()) {
      p.fail("table",
             "is " + std::to_string(table_.rows()) + "x" + std::to_string(table_.cols()) + " but rows has " +
                 std::to_string(rows_.size()) + " breakpoints and cols " + std::to_string(cols_.size()) +
                 ": give one row per breakpoint of rows, each with one value per breakpoint of cols");
    }
    const std::string& i = p.string("interpolate");
    if (i == "linear") {
      interp_ = Interp::Linear;
    } else if (i == "nearest") {
      interp_ = Interp::Nearest;
    } else if (i == "flat") {
      interp_ = Interp::Flat;
    } else {
      p.fail("interpolate", "must be 'linear', 'nearest' or 'flat', not '" + i + "'");
    }
    const std::string& e = p.string("extrapolate");
    if (e != "clip" && e != "linear") p.fail("extrapolate", "must be 'clip' or 'linear', not '" + e + "'");
    linear_ = e == "linear";
    if (linear_ && interp_ != Interp::Linear) {
      p.fail("extrapolate",
             "linear needs interpolate: linear (nearest and flat hold the end values: use clip)");
    }
    add_input("u1", kInherit, {"row coordinates, looked up in rows"});
    add_input("u2", kInherit, {"column coordinates, looked up in cols"});
    add_output("y", kInherit,
               {"the table at each (u1, u2) pair", "widest of u1, u2 (a width-1 input is repeated)"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    require_width_or_one(in, out[0], p);
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    const auto u1 = io.in(0), u2 = io.in(1);
    for (size_t k = 0; k < y.size(); ++k) y[k] = at(u1[u1.size() == 1 ? 0 : k], u2[u2.size() == 1 ? 0 : k]);
  }

 private:
  // Where u falls on axis x: the cell's lower index j (0…n-2) and the fraction s in it, s in [0, 1] unless
  // extrapolating linearly. Nearest and flat turn s into 0 or 1, so one bilinear formula serves all three.
  void locate(const Eigen::VectorXd& x, double u, Eigen::Index& j, double& s) const {
    const Eigen::Index n = x.size();
    if (!linear_) u = std::clamp(u, x(0), x(n - 1));
    j = segment(x, u);
    s = fraction(x, j, u);
    if (interp_ == Interp::Nearest) s = s >= 0.5 ? 1 : 0;  // a tie goes to the upper breakpoint
    if (interp_ == Interp::Flat) s = s >= 1 ? 1 : 0;       // the breakpoint at or below u
  }

  double at(double u1, double u2) const {
    Eigen::Index i = 0, j = 0;
    double s = 0, r = 0;
    locate(rows_, u1, i, s);
    locate(cols_, u2, j, r);
    const double lo = table_(i, j) + r * (table_(i, j + 1) - table_(i, j));
    const double hi = table_(i + 1, j) + r * (table_(i + 1, j + 1) - table_(i + 1, j));
    return lo + s * (hi - lo);
  }

  Eigen::VectorXd rows_, cols_;
  Eigen::MatrixXd table_;
  Interp interp_ = Interp::Linear;
  bool linear_ = false;
};

}  // namespace

BlockInfo lookup_2d_info() {
  return {.type = "lookup_2d",
          .doc = R"(2-D lookup table, as Simulink's 2-D Lookup Table: y = table interpolated at (u1, u2), u1
          along the row breakpoints `rows` and u2 along the column breakpoints `cols`, for each component
          (a width-1 input is repeated). table has one row per breakpoint of rows and one column per
          breakpoint of cols. interpolate: linear (bilinear in each cell), nearest (the nearest breakpoint
          in each direction, a tie going up) or flat (the breakpoint at or below, Simulink's 'Flat').
          extrapolate: clip (the inputs are held at the ends of the breakpoints, Simulink's 'Clip') or
          linear (the end cells are extended; linear interpolation only). The breakpoint search is
          lookup_1d's. No state: its sample time is that of its inputs.)",
          .params = {required_param("rows", ParamType::Vector,
                                    "row breakpoints (for u1), strictly increasing (at least two)"),
                     required_param("cols", ParamType::Vector,
                                    "column breakpoints (for u2), strictly increasing (at least two)"),
                     required_param("table", ParamType::Matrix,
                                    "values, one row per row breakpoint, one column per column breakpoint"),
                     param("interpolate", ParamType::String, "linear", "'linear', 'nearest' or 'flat'"),
                     param("extrapolate", ParamType::String, "clip",
                           "'clip' (hold the end values) or 'linear' (extend the end cells)")},
          .sample_time = SampleTime::Inherited,
          .example = "{rows: [0, 1], cols: [0, 1, 2], table: [[0, 1, 2], [10, 11, 12]], interpolate: linear}",
          .make = factory<Lookup2d>};
}

}  // namespace blocksim
