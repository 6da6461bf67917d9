#include "blocks/framework/registry.hpp"
#include "blocks/math/abs.hpp"
#include "blocks/math/demux.hpp"
#include "blocks/math/function.hpp"
#include "blocks/math/gain.hpp"
#include "blocks/math/lookup_1d.hpp"
#include "blocks/math/mux.hpp"
#include "blocks/math/product.hpp"
#include "blocks/math/quantizer.hpp"
#include "blocks/math/saturation.hpp"
#include "blocks/math/sum.hpp"

namespace blocksim {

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
