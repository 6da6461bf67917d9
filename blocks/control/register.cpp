#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp.
BlockInfo pid_info();
BlockInfo smc_info();
BlockInfo ismc_info();
BlockInfo computed_torque_info();

void register_control_blocks(Registry& r) {
  r.add(pid_info());
  r.add(smc_info());
  r.add(ismc_info());
  r.add(computed_torque_info());
}

}  // namespace blocksim
