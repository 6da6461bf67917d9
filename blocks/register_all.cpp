// The block library: one registration function per kind, each in its folder's register.cpp.
#include "blocks/framework/registry.hpp"

namespace blocksim {

void register_source_blocks(Registry& r);
void register_math_blocks(Registry& r);
void register_continuous_blocks(Registry& r);
void register_discrete_blocks(Registry& r);
void register_sink_blocks(Registry& r);
void register_robot_blocks(Registry& r);
void register_control_blocks(Registry& r);
void register_structure_blocks(Registry& r);

const Registry& builtin_registry() {
  static const Registry registry = [] {
    Registry r;
    register_source_blocks(r);
    register_math_blocks(r);
    register_continuous_blocks(r);
    register_discrete_blocks(r);
    register_sink_blocks(r);
    register_robot_blocks(r);
    register_control_blocks(r);
    register_structure_blocks(r);
    return r;
  }();
  return registry;
}

}  // namespace blocksim
