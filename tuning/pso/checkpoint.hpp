#pragma once
// Checkpoints: the complete swarm State as text, so that a tuning run can be interrupted and resumed with
// exactly the result of an uninterrupted run.
//
// Format (one record per line, space-separated; doubles in shortest round-trip form from std::to_chars, which
// reads back to the identical bits, including inf and nan; RNG words in hex):
//   blocksim-pso-checkpoint 1
//   fingerprint <16 hex digits>        FNV-1a 64 of the spec lines below
//   spec <key> <values...>             every problem/option field that shapes the trajectory (not the thread
//   ...                                count, which does not); a checkpoint whose spec differs is refused
//   state <key> <value>                iteration, evaluations, failures, seconds, gbest_value
//   gbest <values...>
//   particle <i> <pbest_value>  then lines  x ..., v ..., p ..., rng <4 hex words>
//   history <iteration> <best> <swarm_best> <mean> <worst> <evaluations> <failures> <seconds>
//   end                                (a file without it is truncated and refused)
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>

#include "tuning/pso/options.hpp"
#include "tuning/pso/problem.hpp"
#include "tuning/pso/state.hpp"

namespace blocksim::pso {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The "spec" lines (without the "spec " prefix), one per line.
std::string spec_text(const Problem& problem, const Options& options);
std::uint64_t fingerprint(const Problem& problem, const Options& options);

void write_checkpoint(std::ostream& out, const Problem& problem, const Options& options, const State& state);
// Throws CheckpointError naming `source` for a malformed or truncated checkpoint, or one written for a
// different problem/options (the message names the first field that differs).
State read_checkpoint(std::istream& in, const Problem& problem, const Options& options,
                      const std::string& source);

// Writes `path` + ".tmp" and renames it over `path`, so `path` always holds a complete checkpoint.
void save_checkpoint(const std::filesystem::path& path, const Problem& problem, const Options& options,
                     const State& state);
State load_checkpoint(const std::filesystem::path& path, const Problem& problem, const Options& options);

}  // namespace blocksim::pso
