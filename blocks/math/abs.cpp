// y = |u|, elementwise.
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Abs final : public Block {
 public:
  explicit Abs(const Params& /*p*/) {
    add_input("u");
    add_output("y");
  }
  void outputs(const BlockIo& io) const override { io.vout(0) = io.vin(0).cwiseAbs(); }
};

}  // namespace

BlockInfo abs_info() {
  BlockInfo info;
  info.type = "abs";
  info.kind = "math";
  info.doc = "Absolute value of each component.";
  info.inputs = {{"u", "inherited", "input signal"}};
  info.outputs = {{"y", "width of u", "|u|"}};
  info.sample_time = SampleTime::Inherited;
  info.example = "{}";
  info.make = [](const Params& p) { return std::make_unique<Abs>(p); };
  return info;
}

}  // namespace blocksim
