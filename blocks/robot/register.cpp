#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp.
BlockInfo robot_dynamics_info();
BlockInfo robot_fk_info();
BlockInfo robot_ik_info();
BlockInfo robot_inverse_dynamics_info();

void register_robot_blocks(Registry& r) {
  r.add(robot_dynamics_info());
  r.add(robot_fk_info());
  r.add(robot_ik_info());
  r.add(robot_inverse_dynamics_info());
}

}  // namespace blocksim
