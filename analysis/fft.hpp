#pragma once
// In-place iterative radix-2 FFT (Cooley–Tukey, decimation in time). Eigen's core has no FFT and the
// chattering index needs only power spectra of a few thousand samples, so a small self-contained one is
// enough.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace blocksim::metrics {

// Smallest power of two >= n (1 for n = 0).
std::size_t next_pow2(std::size_t n);

// Precomputed twiddles for one transform size, reused across calls so repeated transforms do not allocate.
class FftPlan {
 public:
  explicit FftPlan(std::size_t n = 0) { reset(n); }
  // n must be a power of two; recomputes only when n changes.
  void reset(std::size_t n);
  std::size_t size() const { return n_; }
  // Forward DFT X_k = Σ x_j exp(−2πi jk/N) of data.size() == size() values, in place.
  void forward(std::span<std::complex<double>> data) const;

 private:
  std::size_t n_ = 0;
  std::vector<std::complex<double>>
      twiddle_;  // exp(−2πi k/N), k < N/2, computed directly (no recurrence drift)
};

}  // namespace blocksim::metrics
