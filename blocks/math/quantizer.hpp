#pragma once
#include "blocks/framework/registry.hpp"

namespace blocksim {

// y = q round(u / q), elementwise, halves rounded away from zero.
BlockInfo quantizer_info();

}  // namespace blocksim
