#pragma once
#include "blocks/framework/registry.hpp"

namespace blocksim {

// d[k] = (u[k] - u[k-1]) / T, d[0] = 0, optionally low-passed: y[k] = a y[k-1] + (1 - a) d[k], a =
// exp(-T/tau).
BlockInfo discrete_derivative_info();

}  // namespace blocksim
