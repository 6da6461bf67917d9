#include "blocks/discrete/delay.hpp"
#include "blocks/discrete/discrete_derivative.hpp"
#include "blocks/discrete/discrete_integrator.hpp"
#include "blocks/discrete/rate_limiter.hpp"
#include "blocks/discrete/unit_delay.hpp"
#include "blocks/discrete/zero_order_hold.hpp"
#include "blocks/framework/registry.hpp"

namespace blocksim {

void register_discrete_blocks(Registry& r) {
  r.add(unit_delay_info());
  r.add(zero_order_hold_info());
  r.add(discrete_integrator_info());
  r.add(delay_info());
  r.add(rate_limiter_info());
  r.add(discrete_derivative_info());
}

}  // namespace blocksim
