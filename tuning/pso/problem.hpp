#pragma once
// What the swarm minimises: a box-bounded objective over `dimension()` real parameters.
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace blocksim::pso {

// Must be safe to call from several threads at once (each call independent of the others). A non-finite
// result or an exception marks the point as failed: it costs Options::penalty and is counted, and the run
// goes on.
using Objective = std::function<double(std::span<const double> x)>;

struct Problem {
  std::vector<double> lower;  // per dimension, finite, lower < upper
  std::vector<double> upper;
  // Per dimension (empty = all linear): search log(x) uniformly instead of x, for parameters spanning decades
  // (a gain from 0.1 to 200). Requires lower > 0. The objective always sees x itself, never log(x).
  std::vector<bool> log_scale;
  std::vector<std::string> names;  // optional, for messages and readable checkpoints
  // Identifies the objective in checkpoint fingerprints (e.g. a hash of the tune spec and diagram): a
  // function cannot be compared, so the caller states what it is.
  std::string identity;
  Objective objective;

  std::size_t dimension() const { return lower.size(); }
  bool is_log(std::size_t d) const { return d < log_scale.size() && log_scale[d]; }
  // Name of dimension d for messages: names[d] or "x[d]".
  std::string name(std::size_t d) const;
};

// Throws std::invalid_argument naming the first thing wrong.
void validate(const Problem& p);

// The swarm moves in "search space": x for linear dimensions, log(x) for log-scale ones.
double search_lower(const Problem& p, std::size_t d);
double search_upper(const Problem& p, std::size_t d);
// Maps a search-space coordinate back to the user's value, clamped into [lower, upper] so that rounding in
// exp(log(x)) can never hand the objective a value outside the bounds; a coordinate on (or past) a
// search-space bound gives exactly that bound.
double to_user(const Problem& p, std::size_t d, double y);
void to_user(const Problem& p, std::span<const double> y, std::span<double> x);

}  // namespace blocksim::pso
