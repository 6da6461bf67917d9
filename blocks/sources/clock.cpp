// y = t, the simulation time.
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Clock final : public Block {
 public:
  explicit Clock(const Params& /*p*/) { add_output("y", 1, {"t in s"}); }
  void outputs(const BlockIo& io) const override { io.out(0)[0] = io.t; }
};

}  // namespace

BlockInfo clock_info() {
  return {.type = "clock",
          .doc = "Outputs the simulation time t (the solver stage time).",
          .sample_time = SampleTime::Continuous,
          .example = "{}",
          .make = factory<Clock>};
}

}  // namespace blocksim
