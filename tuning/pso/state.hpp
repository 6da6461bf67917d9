#pragma once
// Everything a swarm is made of between two iterations. Saving this (checkpoint.hpp) and loading it back
// gives a swarm that continues exactly as the original would have.
#include <cstddef>
#include <vector>

#include "tuning/pso/rng.hpp"

namespace blocksim::pso {

// One line of the convergence history, written after each iteration.
struct IterationRecord {
  std::size_t iteration = 0;  // 1 for the first iteration (the evaluation of the initial swarm)
  double best = 0.0;          // best value found so far (gbest): never increases
  // Best, mean and worst value of this iteration's evaluations that ran to the end: neither failed nor
  // stopped early (all three are the penalty when every evaluation failed, NaN when the others were all
  // stopped).
  double swarm_best = 0.0;
  double mean = 0.0;
  double worst = 0.0;
  std::size_t evaluations = 0;  // total so far
  std::size_t failures = 0;     // total so far
  double seconds = 0.0;         // wall-clock time so far, including time before a resume
};

// Positions, velocities and personal bests are stored particle after particle, `dimension` values each, in
// search space (log(x) for log-scale dimensions).
struct State {
  std::size_t iteration = 0;  // iterations completed; x holds the positions the next iteration evaluates
  std::vector<double> x;
  std::vector<double> v;
  std::vector<double> pbest;
  std::vector<double> pbest_value;  // +inf until the particle has a successful evaluation (or the penalty)
  std::vector<double> gbest;        // best of all pbest
  double gbest_value = 0.0;
  std::vector<Xoshiro256ss> rng;  // one stream per particle
  std::size_t evaluations = 0;
  std::size_t failures = 0;
  double seconds = 0.0;
  std::vector<IterationRecord> history;
};

}  // namespace blocksim::pso
