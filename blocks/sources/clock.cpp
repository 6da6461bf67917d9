// y = t, the simulation time.
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Clock final : public Block {
 public:
  explicit Clock(const Params& /*p*/) { add_output("y", 1); }
  void outputs(const BlockIo& io) const override { io.out(0)[0] = io.t; }
};

}  // namespace

BlockInfo clock_info() {
  BlockInfo info;
  info.type = "clock";
  info.kind = "sources";
  info.doc = "Outputs the simulation time t (the solver stage time).";
  info.outputs = {{"y", "1", "t in s"}};
  info.sample_time = SampleTime::Continuous;
  info.example = "{}";
  info.make = [](const Params& p) { return std::make_unique<Clock>(p); };
  return info;
}

}  // namespace blocksim
