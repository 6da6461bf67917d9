// A profile of time from a table (times, values): linear interpolation or zero-order hold, optionally
// repeated with period = the last time.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace blocksim {

namespace {

class Piecewise final : public Block {
 public:
  explicit Piecewise(const Params& p)
      : times_(p.vector("times")),
        hold_(p.string("interpolation") == "hold"),
        repeat_(p.boolean("repeat")),
        block_loc_(p.block_loc()),
        block_name_(p.block_name()) {
    const std::string& mode = p.string("interpolation");
    if (mode != "linear" && mode != "hold")
      p.fail("interpolation", "must be 'linear' or 'hold', not '" + mode + "'");
    if (times_.size() == 0) p.fail("times", "needs at least one time");
    if (!(times_(0) >= 0)) p.fail("times", "must start at 0 or later");
    for (Eigen::Index i = 1; i < times_.size(); ++i) {
      if (!(times_(i) > times_(i - 1))) {
        p.fail("times", "must be strictly increasing (time " + std::to_string(i + 1) +
                            " is not after the one before it)");
      }
    }
    last_ = times_.size() - 1;
    period_ = times_(last_);
    if (repeat_ && !(period_ > 0)) p.fail("repeat", "needs a last time > 0 (it is the period)");

    // A plain list is one number per time (a column); a list of lists is one row per time.
    const Value& v = p.value("values");
    if (v.kind != Value::Kind::Numbers) p.fail("values", "expected numbers, got text");
    values_ = v.numbers;
    if (values_.rows() != times_.size()) {
      p.fail("values", "has " + std::to_string(values_.rows()) + " rows but times has " +
                           std::to_string(times_.size()) +
                           " (one row per time; write a vector row as a list in a list: [[1, 2]])");
    }
    if (values_.cols() == 0) p.fail("values", "needs at least one number per row");
    add_output("y", static_cast<int>(values_.cols()), {"the profile at t", "length of a row of values"});
  }

  // The row and the knots around t are chosen at t_major, and every knot is a breakpoint: so a solver step
  // never straddles a knot, the stage that ends a step on a hold edge (or on the wrap of a repeated profile)
  // still sees the level or segment of that step, and the step that starts there sees the new one at all
  // its stages (see BlockIo::t_major). Within a linear segment the value follows t itself.
  void outputs(const BlockIo& io) const override {
    const double k = period_index(io.t_major);
    const Eigen::Index i = row_at(k, io.t_major);
    auto y = io.out(0);
    if (i < 0 || i == last_ || hold_) {  // before the first time, after the last, or zero-order hold
      const Eigen::Index r = std::max<Eigen::Index>(i, 0);
      for (size_t j = 0; j < y.size(); ++j) y[j] = values_(r, static_cast<Eigen::Index>(j));
      return;
    }
    const double t0 = knot(k, i), t1 = knot(k, i + 1);
    // Clamped to the segment: a step that ends within the simulator's tolerance past a knot must not
    // extrapolate beyond the profile.
    const double s = std::clamp((io.t - t0) / (t1 - t0), 0.0, 1.0);
    for (size_t j = 0; j < y.size(); ++j) {
      const auto c = static_cast<Eigen::Index>(j);
      y[j] = values_(i, c) + s * (values_(i + 1, c) - values_(i, c));
    }
  }

  // Every knot in (0, t_end]: hold edges, kinks of a linear profile, and the wrap of a repeated one.
  void breakpoints(double t_end, std::vector<double>& times) const override {
    auto add = [&](double t) {
      if (t > 0 && t <= t_end) times.push_back(t);
    };
    if (!repeat_) {
      for (double t : times_) add(t);
      return;
    }
    if (last_ == 0) return;  // one row repeated: a constant
    if (t_end / period_ * static_cast<double>(last_ + 1) > kMaxBreakpoints) {
      throw InputError(block_loc_, block_prefix(block_name_) +
                                       "repeated with its period (the last time), the profile has more "
                                       "than 1e7 knots before t_end");
    }
    for (double k = 0; period_start(k) <= t_end; ++k) {
      // With times starting at 0 the first knot of a period is the end of the one before it: not twice.
      for (Eigen::Index i = times_(0) > 0 ? 0 : 1; i <= last_; ++i) add(knot(k, i));
    }
  }

 private:
  // Knot times are computed by these expressions only, here and in breakpoints(), so a solver that lands
  // exactly on a breakpoint selects the new row, bit for bit. The last knot of period k is the start of
  // period k+1 itself (not start + last time, which may round differently).
  double period_start(double k) const { return repeat_ ? k * period_ : 0.0; }
  double knot(double k, Eigen::Index i) const {
    return repeat_ && i == last_ ? period_start(k + 1) : period_start(k) + times_(i);
  }

  // The period that t is in (0 without repeat).
  double period_index(double t) const {
    if (!repeat_ || !(t > 0)) return 0;
    double k = std::floor(t / period_);
    if (period_start(k + 1) <= t) k += 1;  // floor() may be one off next to a wrap
    if (k > 0 && period_start(k) > t) k -= 1;
    return k;
  }

  // The last row i whose knot is <= t, or -1 before the first knot. Binary search: profiles can be long.
  Eigen::Index row_at(double k, double t) const {
    Eigen::Index lo = -1, hi = last_ + 1;  // knot(lo) <= t < knot(hi), with virtual ends
    while (hi - lo > 1) {
      const Eigen::Index mid = lo + (hi - lo) / 2;
      (knot(k, mid) <= t ? lo : hi) = mid;
    }
    return lo;
  }

  Eigen::VectorXd times_;
  Eigen::MatrixXd values_;  // one row per time
  bool hold_, repeat_;
  Eigen::Index last_ = 0;
  double period_ = 0;
  SourceLoc block_loc_;
  std::string block_name_;
};

}  // namespace

BlockInfo piecewise_info() {
  return {
      .type = "piecewise",
      .doc = R"(Piecewise profile of time from a table, as Simulink's Signal Builder / Repeating Sequence:
          row i of values is the output at times_i; in between, linear interpolation (interpolation:
          linear) or the row of the last time <= t (interpolation: hold, zero-order). Before the first time
          the first row holds, after the last time the last row. With repeat: true the profile repeats with
          period = the last time (the last row is then the end of a linear ramp; with hold it only marks
          the end of the period). A row may be a vector, so one block drives several joints. Every time is
          a solver breakpoint, so edges and kinks are exact.)",
      .params =
          {required_param("times", ParamType::Vector, "knot times in s, strictly increasing, the first >= 0")
               .at_least(0),
           required_param(
               "values", ParamType::Matrix,
               "one row per time: a list of numbers (scalar output) or a list of lists (vector output)"),
           param("interpolation", ParamType::String, "linear",
                 "'linear' (ramps between the knots) or 'hold' (steps at the knots)"),
           param("repeat", ParamType::Bool, "false", "repeat the profile with period = the last time")},
      .sample_time = SampleTime::Continuous,
      .example = "{times: [0, 1, 3], values: [0, 1, 1]}",
      .make = factory<Piecewise>};
}

}  // namespace blocksim
