#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp.
BlockInfo scope_info();
BlockInfo terminator_info();

void register_sink_blocks(Registry& r) {
  r.add(scope_info());
  r.add(terminator_info());
}

}  // namespace blocksim
