// y = |u|, elementwise.
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Abs final : public Block {
 public:
  explicit Abs(const Params& /*p*/) {
    add_input("u", kInherit, {"input signal"});
    add_output("y", kInherit, {"|u|", "width of u"});
  }
  void outputs(const BlockIo& io) const override { io.vout(0) = io.vin(0).cwiseAbs(); }
};

}  // namespace

BlockInfo abs_info() {
  return {.type = "abs",
          .doc = "Absolute value of each component.",
          .sample_time = SampleTime::Inherited,
          .example = "{}",
          .make = factory<Abs>};
}

}  // namespace blocksim
