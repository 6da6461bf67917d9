// y = u at the previous major step, y = x0 at the first: a one-step delay that breaks algebraic loops.
#include "blocks/discrete/one_step_hold.hpp"

namespace blocksim {

namespace {

// Without a sample_time the engine calls update() at every major step (a block with discrete states and no
// sample time); with one, at its hits.
class Memory final : public OneStepHold {
 public:
  explicit Memory(const Params& p)
      : OneStepHold(p, "signal to hold (no direct feedthrough)", "u at the previous major step") {}
};

}  // namespace

BlockInfo memory_info() {
  return {.type = "memory",
          .doc = R"(Memory, as Simulink's: outputs its input from the previous major step, x0 at the first
              (t = 0). No direct feedthrough, so it breaks algebraic loops. "Previous step" is the
              solver's last major step: under euler and rk4 one step dt before (less where a step is cut
              short to land on a sample hit or a breakpoint); under dopri5, bdf and adams the last
              accepted step, whose length the solver chooses from its tolerances (steps also end at log
              times, sample hits, breakpoints and events, each a major step), so the delay varies with
              the step size. The output is constant between major
              steps. With a block-level sample_time it holds the input of the previous hit instead, as
              unit_delay does.)",
          .params = {param("x0", ParamType::Vector, "0", "output until the first major step after t = 0")},
          .sample_time = SampleTime::Inherited,
          .example = "{x0: 0}",
          .make = factory<Memory>};
}

}  // namespace blocksim
