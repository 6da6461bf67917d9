#pragma once
#include "blocks/framework/registry.hpp"

namespace blocksim {

// y[k] = u[k-N], y[k] = x0 for k < N: delays its input by N sample periods.
BlockInfo delay_info();

}  // namespace blocksim
