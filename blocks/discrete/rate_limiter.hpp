#pragma once
#include "blocks/framework/registry.hpp"

namespace blocksim {

// y[k] = y[k-1] + clamp(u[k] - y[k-1], falling T, rising T), y[-1] = y0: limits the slew rate of a signal.
BlockInfo rate_limiter_info();

}  // namespace blocksim
