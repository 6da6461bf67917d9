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
  BlockInfo info;
  info.type = "clock";
  info.doc = "Outputs the simulation time t (the solver stage time).";
  info.sample_time = SampleTime::Continuous;
  info.example = "{}";
  info.make = factory<Clock>;
  return info;
}

}  // namespace blocksim
