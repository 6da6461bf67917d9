// Rectangular pulse train: amplitude for the first duty*period of each period after delay, 0 otherwise.
#include "blocks/framework/registry.hpp"

#include <cmath>

#include "util/number_format.hpp"

namespace blocksim {

namespace {

class Pulse final : public Block {
 public:
  explicit Pulse(const Params& p)
      : amplitude_(p.vector("amplitude")),
        period_(p.real("period")),
        duty_(p.real("duty")),
        delay_(p.real("delay")),
        block_loc_(p.block_loc()),
        block_name_(p.block_name()) {
    if (amplitude_.size() == 0) p.fail("amplitude", "needs at least one number");
    if (!(period_ > 0)) p.fail("period", "must be > 0");
    add_output("y", static_cast<int>(amplitude_.size()), {"the pulse train", "length of amplitude"});
  }

  // t_major: the output is piecewise constant and every edge is a breakpoint, so evaluating at the start of
  // the major step gives each solver step the level it really has (see BlockIo::t_major).
  void outputs(const BlockIo& io) const override {
    const bool on = high_at(io.t_major);
    auto y = io.out(0);
    for (size_t i = 0; i < y.size(); ++i) y[i] = on ? amplitude_(static_cast<Eigen::Index>(i)) : 0.0;
  }

  void breakpoints(double t_end, std::vector<double>& times) const override {
    if (duty_ <= 0 || t_end < delay_) return;  // never high, or not before t_end: no edges
    if (duty_ >= 1) {                          // high from delay on: a single edge
      if (delay_ > 0) times.push_back(delay_);
      return;
    }
    if ((t_end - delay_) / period_ * 2 > kMaxBreakpoints) {
      throw InputError(block_loc_, block_prefix(block_name_) + "pulse period " + format_number(period_) +
                                       " s gives more than 1e7 edges before t_end");
    }
    for (double k = 0;; ++k) {
      const double rise = rise_time(k);
      if (rise > t_end) break;
      if (rise > 0) times.push_back(rise);
      const double fall = fall_time(k);
      if (fall <= t_end) times.push_back(fall);
    }
  }

 private:
  // Edge times are computed by these two expressions only, both here and in high_at(), so a solver that
  // lands exactly on a breakpoint sees the new level, bit for bit.
  double rise_time(double k) const { return delay_ + k * period_; }
  double fall_time(double k) const { return rise_time(k) + duty_ * period_; }

  bool high_at(double t) const {
    if (t < delay_ || duty_ <= 0) return false;
    double k = std::floor((t - delay_) / period_);
    if (rise_time(k + 1) <= t) k += 1;  // floor() may be one off next to an edge
    if (rise_time(k) > t) k -= 1;
    return duty_ >= 1 || t < fall_time(k);
  }

  Eigen::VectorXd amplitude_;
  double period_, duty_, delay_;
  SourceLoc block_loc_;
  std::string block_name_;
};

}  // namespace

BlockInfo pulse_info() {
  return {.type = "pulse",
          .doc = R"(Pulse train: y = amplitude during [delay + k*period, delay + k*period + duty*period)
              for k = 0, 1, ..., else 0. Every edge is a solver breakpoint, so edges are exact.)",
          .params = {param("amplitude", ParamType::Vector, "1",
                           "level while high (a list gives one component each)"),
                     param("period", ParamType::Real, "1", "period in s (> 0)"),
                     param("duty", ParamType::Real, "0.5", "fraction of each period spent high").within(0, 1),
                     param("delay", ParamType::Real, "0", "time of the first rising edge, in s").at_least(0)},
          .sample_time = SampleTime::PiecewiseConstant,
          .example = "{amplitude: 1, period: 2, duty: 0.25}",
          .make = factory<Pulse>};
}

}  // namespace blocksim
