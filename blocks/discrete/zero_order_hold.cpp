// Samples its input at each hit and holds it until the next.
#include "blocks/framework/registry.hpp"

#include <algorithm>

namespace blocksim {

namespace {

// The hold itself is the simulator's: a discrete block's outputs are computed at its hits only and kept
// in the Context in between. So the block just passes its input through when it fires.
class ZeroOrderHold final : public Block {
 public:
  explicit ZeroOrderHold(const Params& /*p*/) {
    add_input("u", kInherit, {"signal to sample"});
    add_output("y", kInherit, {"u at the latest hit", "width of u"});
  }
  void outputs(const BlockIo& io) const override {
    const auto u = io.in(0);
    std::copy(u.begin(), u.end(), io.out(0).begin());
  }
};

}  // namespace

BlockInfo zero_order_hold_info() {
  return {.type = "zero_order_hold",
          .doc = R"(Zero-order hold: samples u at each sample hit and holds it until the next. Needs a
              block-level sample_time.)",
          .sample_time = SampleTime::Discrete,
          .example = "{}",
          .make = factory<ZeroOrderHold>};
}

}  // namespace blocksim
