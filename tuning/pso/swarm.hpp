#pragma once
// Synchronous particle swarm: each step evaluates every particle (possibly in parallel), then updates the
// personal bests, then the neighbourhood/global bests, then moves every particle. Updates are applied in
// particle order from per-particle random streams, so a run is a pure function of (problem, options) whatever
// the number of threads, and a swarm restored from a checkpoint continues bit for bit like the original.
#include <filesystem>
#include <string>
#include <vector>

#include "tuning/pso/evaluator.hpp"
#include "tuning/pso/options.hpp"
#include "tuning/pso/problem.hpp"
#include "tuning/pso/state.hpp"

namespace blocksim::pso {

enum class StopReason { running, iterations, stalled };

class Swarm {
 public:
  // A fresh swarm: positions uniform over the box, velocities uniform in [-vmax, vmax] (throws
  // std::invalid_argument for a bad problem or options).
  Swarm(Problem problem, Options options);
  // A swarm in a given state (e.g. loaded from a checkpoint); the state's sizes must fit the problem/options.
  Swarm(Problem problem, Options options, State state);
  // Loads a checkpoint written by save(); throws CheckpointError if it was written for other problem/options.
  static Swarm resume(Problem problem, Options options, const std::filesystem::path& checkpoint);

  // One iteration. Does nothing once done().
  void step(Evaluator& evaluator);
  bool done() const { return stop_reason() != StopReason::running; }
  StopReason stop_reason() const;

  // Writes a checkpoint atomically (temporary file, then rename).
  void save(const std::filesystem::path& checkpoint) const;

  const State& state() const { return state_; }
  const Problem& problem() const { return problem_; }
  const Options& options() const { return options_; }
  // Best point found so far, in user space (exactly the point that was evaluated), and its value.
  std::vector<double> best_position() const;
  double best_value() const { return state_.gbest_value; }
  // First failure message of the last step (empty if none failed), for progress reports.
  const std::string& last_error() const { return last_error_; }

 private:
  void init_buffers();
  void apply(const std::vector<Evaluation>& results);
  void move();
  const double* neighbourhood_best(std::size_t i) const;

  Problem problem_;
  Options options_;
  State state_;
  std::size_t dim_ = 0;
  std::vector<double> lo_, hi_, vmax_;  // search-space box and speed limit per dimension
  double chi_ = 1.0;
  std::vector<double> points_;  // user-space positions handed to the evaluator (reused every step)
  std::vector<Evaluation> results_;
  std::string last_error_;
};

}  // namespace blocksim::pso
