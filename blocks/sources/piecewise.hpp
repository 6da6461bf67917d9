#pragma once
#include "blocks/framework/registry.hpp"

namespace blocksim {

// A profile of time from a table (times, values): linear interpolation or zero-order hold, optionally
// repeated with period = the last time.
BlockInfo piecewise_info();

}  // namespace blocksim
