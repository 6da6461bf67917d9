#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp.
BlockInfo gain_info();
BlockInfo sum_info();
BlockInfo product_info();
BlockInfo mux_info();
BlockInfo demux_info();
BlockInfo saturation_info();
BlockInfo abs_info();
BlockInfo function_info();
BlockInfo quantizer_info();
BlockInfo lookup_1d_info();

void register_math_blocks(Registry& r) {
  r.add(gain_info());
  r.add(sum_info());
  r.add(product_info());
  r.add(mux_info());
  r.add(demux_info());
  r.add(saturation_info());
  r.add(abs_info());
  r.add(function_info());
  r.add(quantizer_info());
  r.add(lookup_1d_info());
}

}  // namespace blocksim
