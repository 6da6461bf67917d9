#pragma once
// Size and chattering of a torque signal τ(t), over in-memory samples.
// - peak_abs: max |τ|.
// - total_variation_per_s: Σ|τ_i − τ_{i−1}| / (t_end − t0). A chattering sign-switching controller scores
//   high; a smooth one scores about (range of τ)/duration.
// - hf_power_share: the fraction of the power of the detrended signal above `cutoff_hz`. The signal is taken
//   on its own uniform grid (or linearly resampled onto one with the same number of points when the log
//   times are not uniform), its least-squares straight line removed (so a drift does not look like a jump at
//   the periodic wrap-around), zero-padded to a power of two and transformed (rectangular window; FFTW, see
//   analysis/fft.hpp). Share = Σ|X_k|² over bins with |f_k| > cutoff / Σ|X_k|² over all bins. 0 when the
//   detrended signal is zero (a straight line) or the cut-off is at or above the Nyquist frequency.
#include <complex>
#include <span>
#include <vector>

#include "analysis/fft.hpp"

namespace blocksim::analysis {

struct TorqueOptions {
  double cutoff_hz = 5.0;  // > 0
};

struct TorqueMetrics {
  double peak_abs = 0;
  double total_variation = 0;        // Σ|Δτ|
  double total_variation_per_s = 0;  // NaN when the samples span no time
  double hf_power_share = 0;         // in [0, 1]; NaN when the samples span no time
  double sample_rate_hz = 0;         // of the uniform grid the spectrum was taken on
};

// Buffers reused between calls: after the first call of a given length, no allocation.
class TorqueWorkspace {
 public:
  std::vector<double> samples;  // resampled onto a uniform grid
  std::vector<double> padded;   // detrended, zero-padded to a power of two
  std::vector<std::complex<double>> spectrum;
  RealFft plan;
};

// t and tau have the same length >= 2, t does not decrease; throws std::invalid_argument otherwise.
TorqueMetrics torque_metrics(std::span<const double> t, std::span<const double> tau,
                             const TorqueOptions& options, TorqueWorkspace& work);
TorqueMetrics torque_metrics(std::span<const double> t, std::span<const double> tau,
                             const TorqueOptions& options = {});

// The spectral part alone, on samples already uniform at `sample_rate_hz` (`x` is detrended internally).
double hf_power_share(std::span<const double> x, double sample_rate_hz, double cutoff_hz,
                      TorqueWorkspace& work);

}  // namespace blocksim::analysis
