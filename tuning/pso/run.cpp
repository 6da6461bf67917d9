#include "tuning/pso/run.hpp"

namespace blocksim::pso {

RunResult result_of(const Swarm& swarm) {
  RunResult r;
  r.reason = swarm.stop_reason();
  r.best_position = swarm.best_position();
  r.best_value = swarm.best_value();
  r.iterations = swarm.state().iteration;
  r.evaluations = swarm.state().evaluations;
  r.failures = swarm.state().failures;
  return r;
}

RunResult run(Swarm& swarm, Evaluator& evaluator, const IterationCallback& after_iteration) {
  bool stop = false;
  while (!swarm.done() && !stop) {
    swarm.step(evaluator);
    if (after_iteration && !after_iteration(swarm)) stop = true;
  }
  RunResult r = result_of(swarm);
  r.interrupted = stop && !swarm.done();
  return r;
}

}  // namespace blocksim::pso
