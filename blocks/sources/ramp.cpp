// y = initial + slope * max(0, t - start).
#include "blocks/framework/registry.hpp"

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class Ramp final : public Block {
 public:
  explicit Ramp(const Params& p) {
    const int n = broadcast_common(p, {{"slope", &slope_}, {"start", &start_}, {"initial", &initial_}});
    add_output("y", n, {"the ramp signal", "widest of slope, start, initial"});
  }

  // The output is continuous, so it reads the stage time t; the kink at `start` is a breakpoint, which keeps
  // every solver stage on one side of it.
  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      y[i] = io.t > start_(k) ? initial_(k) + slope_(k) * (io.t - start_(k)) : initial_(k);
    }
  }

  void breakpoints(double t_end, std::vector<double>& times) const override {
    add_breakpoints(start_, t_end, times);
  }

 private:
  Eigen::VectorXd slope_, start_, initial_;
};

}  // namespace

BlockInfo ramp_info() {
  return {.type = "ramp",
          .doc = R"(Ramp: y = initial for t < start, initial + slope*(t - start) after. Parameters may be
              lists (one ramp per output component). The start time is a solver breakpoint.)",
          .params = {param("slope", ParamType::Vector, "1", "rate of change after start, per s"),
                     param("start", ParamType::Vector, "0", "time the ramp starts, in s"),
                     param("initial", ParamType::Vector, "0", "output before the start")},
          .sample_time = SampleTime::Continuous,
          .example = "{slope: 0.5, start: 1}",
          .make = factory<Ramp>};
}

}  // namespace blocksim
