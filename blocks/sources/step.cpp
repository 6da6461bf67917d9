// y = initial before `time`, final from `time` on; the edge is a solver breakpoint.
#include "blocks/framework/registry.hpp"

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class Step final : public Block {
 public:
  explicit Step(const Params& p) {
    const int n = broadcast_common(p, {{"time", &time_}, {"initial", &initial_}, {"final", &final_}});
    add_output("y", n, {"the step signal", "widest of time, initial, final"});
  }

  // t_major, not t: a solver stage inside the step that ends on the edge must still see `initial`, and
  // the step that starts on the edge sees `final` at all its stages, so the jump is never smeared.
  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      y[i] = io.t_major >= time_(k) ? final_(k) : initial_(k);
    }
  }

  void breakpoints(double t_end, std::vector<double>& times) const override {
    add_breakpoints(time_, t_end, times);
  }

 private:
  Eigen::VectorXd time_, initial_, final_;
};

}  // namespace

BlockInfo step_info() {
  return {.type = "step",
          .doc = R"(Step: y = initial for t < time, final for t >= time. Any parameter may be a list (one
              step per output component; single numbers are repeated). Each step time is a solver
              breakpoint, so the edge is exact.)",
          .params = {param("time", ParamType::Vector, "1", "step time in s"),
                     param("initial", ParamType::Vector, "0", "output before the step"),
                     param("final", ParamType::Vector, "1", "output from the step time on")},
          .sample_time = SampleTime::PiecewiseConstant,
          .example = "{time: 1, final: 2}",
          .make = factory<Step>};
}

}  // namespace blocksim
