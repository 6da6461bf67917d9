#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp.
BlockInfo integrator_info();
BlockInfo transfer_fcn_info();
BlockInfo state_space_info();
BlockInfo derivative_info();

void register_continuous_blocks(Registry& r) {
  r.add(integrator_info());
  r.add(transfer_fcn_info());
  r.add(state_space_info());
  r.add(derivative_info());
}

}  // namespace blocksim
