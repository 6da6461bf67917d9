#include "blocks/framework/registry.hpp"
#include "blocks/sources/clock.hpp"
#include "blocks/sources/constant.hpp"
#include "blocks/sources/noise.hpp"
#include "blocks/sources/piecewise.hpp"
#include "blocks/sources/pulse.hpp"
#include "blocks/sources/ramp.hpp"
#include "blocks/sources/sine.hpp"
#include "blocks/sources/step.hpp"

namespace blocksim {

void register_source_blocks(Registry& r) {
  r.add(constant_info());
  r.add(step_info());
  r.add(ramp_info());
  r.add(sine_info());
  r.add(pulse_info());
  r.add(clock_info());
  r.add(noise_info());
  r.add(piecewise_info());
}

}  // namespace blocksim
