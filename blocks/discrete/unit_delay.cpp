// y[k] = u[k-1], y[0] = x0: delays its input by one sample period.
#include "blocks/discrete/one_step_hold.hpp"

namespace blocksim {

namespace {

class UnitDelay final : public OneStepHold {
 public:
  explicit UnitDelay(const Params& p)
      : OneStepHold(p, "signal to delay (no direct feedthrough)", "u one sample period ago") {}
};

}  // namespace

BlockInfo unit_delay_info() {
  return {.type = "unit_delay",
          .doc = R"(Unit delay z^-1: at each sample hit k outputs the input of hit k-1 (x0 at the first
              hit). Needs a block-level sample_time; no direct feedthrough, so it breaks algebraic loops.)",
          .params = {param("x0", ParamType::Vector, "0", "output at the first hit")},
          .sample_time = SampleTime::Discrete,
          .example = "{x0: 0}",
          .make = factory<UnitDelay>};
}

}  // namespace blocksim
