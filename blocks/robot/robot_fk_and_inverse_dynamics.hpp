#pragma once
// robot_fk (q -> tool position, rotation vector, 4x4 pose) and robot_inverse_dynamics (q, q', q'' -> tau).
#include "blocks/framework/registry.hpp"

namespace blocksim {
BlockInfo robot_fk_info();
BlockInfo robot_inverse_dynamics_info();
}  // namespace blocksim
