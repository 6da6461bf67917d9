#pragma once
// Chattering counted as torque direction reversals (the study report's "chattering" column), and the root
// mean square of a signal (a torque-effort figure). Not the hf_power_share of torque_metrics.hpp, which the
// tuner's `chattering` metric means: that is a spectral share, this is a count.
//
// Reversals: a reversal is counted once the signal has come back at least `threshold` from its last extreme
// (smaller wiggles are not felt). Walking the samples with the running extreme `ext` and a direction `dir`:
// - Before the first move (dir = 0) `ext` follows the signal, and the direction is set (+1 up, -1 down) as
//   soon as the signal is `threshold` or more away from its first sample; that first move is not a reversal.
// - Moving up (dir = +1): a new maximum moves `ext`; a sample `threshold` or more below `ext` is a reversal
//   (dir becomes -1, `ext` that sample). Moving down mirrors it.
// Sign switching reverses every few samples; a smooth signal almost never, and an initial transient, however
// tall, adds one or two. Thresholds are compared with >= (a swing of exactly `threshold` counts).
#include <cstddef>
#include <span>

namespace blocksim::analysis {

// The number of reversals of `x` (any length; fewer than 2 samples give 0). threshold > 0.
std::size_t count_reversals(std::span<const double> x, double threshold);

// count_reversals / (t.back() - t.front()), or 0 when the samples span no time. t and x have the same length.
double reversals_per_s(std::span<const double> t, std::span<const double> x, double threshold);

// sqrt(mean x^2); 0 for no samples.
double root_mean_square(std::span<const double> x);

}  // namespace blocksim::analysis
