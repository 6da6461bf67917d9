#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp.
BlockInfo constant_info();
BlockInfo step_info();
BlockInfo ramp_info();
BlockInfo sine_info();
BlockInfo pulse_info();
BlockInfo clock_info();
BlockInfo noise_info();
BlockInfo piecewise_info();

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
