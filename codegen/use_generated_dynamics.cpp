#include "codegen/generated_models.hpp"

#include <atomic>

namespace blocksim::codegen {

namespace {
std::atomic<bool> enabled{true};
}  // namespace

void enable_generated_dynamics(bool on) {
  enabled = on;
}

bool use_generated_dynamics(robot::RobotModel& model) {
  if (!enabled) return false;
  for (const robot::GeneratedDynamics& g : generated_models()) {
    if (g.n == model.n && g.matches(model)) {
      model.generated = &g;
      return true;
    }
  }
  return false;
}

}  // namespace blocksim::codegen
