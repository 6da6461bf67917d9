#pragma once
#include "blocks/framework/registry.hpp"

namespace blocksim {

// y = piecewise-linear interpolation of the table (x, y) at u, elementwise; clipped or extrapolated ends.
BlockInfo lookup_1d_info();

}  // namespace blocksim
