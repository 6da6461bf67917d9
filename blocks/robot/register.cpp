#include "blocks/framework/registry.hpp"
#include "blocks/robot/robot_dynamics.hpp"
#include "blocks/robot/robot_ik.hpp"
#include "blocks/robot/robot_fk_and_inverse_dynamics.hpp"

namespace blocksim {

void register_robot_blocks(Registry& r) {
  r.add(robot_dynamics_info());
  r.add(robot_fk_info());
  r.add(robot_ik_info());
  r.add(robot_inverse_dynamics_info());
}

}  // namespace blocksim
