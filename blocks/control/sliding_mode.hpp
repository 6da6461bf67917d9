#pragma once
// The sliding-mode controllers smc and ismc share one implementation: they differ only in the surface (and so
// in the equivalent control). smc.cpp and ismc.cpp give each its own BlockInfo.
#include <memory>
#include <vector>

#include "blocks/framework/block.hpp"
#include "blocks/framework/params.hpp"
#include "blocks/framework/registry.hpp"

namespace blocksim {

enum class Surface {
  Proportional,  // s = de + L e                    (smc: paper eq. 29)
  Integral,      // s = de + 2 L e + L^2 int e dt   (ismc: paper eq. 40, cleaned up)
};

std::unique_ptr<Block> make_sliding_mode(const Params& p, Surface surface);
std::vector<ParamSpec> sliding_mode_params();

}  // namespace blocksim
