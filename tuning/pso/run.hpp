#pragma once
// Running a swarm to the end, with a hook after every iteration for what a tool around it needs: writing a
// checkpoint, printing progress, and stopping early (e.g. on SIGINT: have the signal handler set a
// std::atomic<bool> or std::sig_atomic_t flag and return false from the callback when it is set; the swarm
// then stops after the current iteration, in a state that resumes exactly).
#include <functional>
#include <vector>

#include "tuning/pso/evaluator.hpp"
#include "tuning/pso/swarm.hpp"

namespace blocksim::pso {

// Called after every iteration, with the swarm's history already holding that iteration's record. Return
// false to stop.
using IterationCallback = std::function<bool(const Swarm& swarm)>;

struct RunResult {
  bool interrupted = false;  // the callback asked to stop before the swarm was done
  StopReason reason = StopReason::running;
  std::vector<double> best_position;  // user space
  double best_value = 0.0;
  std::size_t iterations = 0;
  std::size_t evaluations = 0;
  std::size_t failures = 0;
};

RunResult run(Swarm& swarm, Evaluator& evaluator, const IterationCallback& after_iteration = {});

// The result so far of a swarm (run() returns this at its end).
RunResult result_of(const Swarm& swarm);

}  // namespace blocksim::pso
