// Accepts any input and does nothing with it (caps an output that is not needed).
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Terminator final : public Block {
 public:
  // Not feedthrough: it never reads its input, so it can close no algebraic loop.
  explicit Terminator(const Params& /*p*/) {
    add_input("u", kInherit, {"any signal (not read)"}, /*feedthrough=*/false);
  }
  void outputs(const BlockIo& /*io*/) const override {}
};

}  // namespace

BlockInfo terminator_info() {
  return {.type = "terminator",
          .doc = "Accepts a signal of any width and ignores it: marks an output as deliberately unused.",
          .sample_time = SampleTime::Inherited,
          .example = "{}",
          .make = factory<Terminator>};
}

}  // namespace blocksim
