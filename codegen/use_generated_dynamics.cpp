#include "codegen/generated_models.hpp"

#include <atomic>
#include <mutex>
#include <string>
#include <unordered_map>

namespace blocksim::codegen {

namespace {

std::atomic<bool> enabled{true};

// Everything of a model the generated code reads at run time (geometry and gravity are folded into it and
// checked by matches()), as bytes: per joint frame, its inertial and drive data.
std::string run_time_values(const robot::GeneratedDynamics* code, const robot::RobotModel& m) {
  std::string bytes(reinterpret_cast<const char*>(&code), sizeof code);
  const auto put = [&](const double* v, size_t count) {
    bytes.append(reinterpret_cast<const char*>(v), count * sizeof(double));
  };
  for (int k = 0; k < m.n; ++k) {
    const robot::JointFrame& j = m.jf[static_cast<size_t>(k)];
    const double mass_and_drive[] = {j.m, j.jm_link, j.b_link, j.tc_pos_link, j.tc_neg_link};
    put(mass_and_drive, 5);
    put(j.h.data(), 3);
    put(j.Io.data(), 9);
  }
  return bytes;
}

// The distinct (code, values) pairs seen so far, each with its key (1, 2, ...). Compared as bytes, so that
// -0 and +0, or two NaNs, are different values, as they may be to the arithmetic. Touched once per model
// built, never in a simulation step; it holds one entry (about 1 kB) per distinct model of the process.
struct KeyRegistry {
  std::mutex mutex;
  std::unordered_map<std::string, unsigned> keys;

  unsigned key(std::string values) {
    const std::lock_guard lock(mutex);
    const auto next = static_cast<unsigned>(keys.size() + 1);
    return keys.try_emplace(std::move(values), next).first->second;
  }
};

KeyRegistry& registry() {
  static KeyRegistry r;
  return r;
}

}  // namespace

void enable_generated_dynamics(bool on) {
  enabled = on;
}

bool use_generated_dynamics(robot::RobotModel& model) {
  if (!enabled) return false;
  for (const robot::GeneratedDynamics& g : generated_models()) {
    if (g.n == model.n && g.matches(model)) {
      model.generated = &g;
      model.generated_key = registry().key(run_time_values(&g, model));
      return true;
    }
  }
  return false;
}

}  // namespace blocksim::codegen
