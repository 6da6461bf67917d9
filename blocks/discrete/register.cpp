#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp.
BlockInfo unit_delay_info();
BlockInfo zero_order_hold_info();
BlockInfo discrete_integrator_info();
BlockInfo delay_info();
BlockInfo rate_limiter_info();
BlockInfo discrete_derivative_info();

void register_discrete_blocks(Registry& r) {
  r.add(unit_delay_info());
  r.add(zero_order_hold_info());
  r.add(discrete_integrator_info());
  r.add(delay_info());
  r.add(rate_limiter_info());
  r.add(discrete_derivative_info());
}

}  // namespace blocksim
