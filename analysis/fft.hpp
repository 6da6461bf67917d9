#pragma once
// The discrete Fourier transform of real samples, by FFTW (Debian's libfftw3-dev): the torque metrics need
// power spectra of a few thousand samples per run, and a tuning computes thousands of them on many threads.
#include <complex>
#include <cstddef>
#include <memory>
#include <span>

namespace blocksim::analysis {

// Smallest power of two >= n (1 for n = 0).
std::size_t next_pow2(std::size_t n);

// An FFTW plan for the forward transform of n real values, X_k = Σ x_j exp(−2πi jk/n) for k = 0 … n/2 (the
// other half is the complex conjugate of these). Made once per size and kept, so repeated transforms of one
// size plan nothing and allocate nothing. Any n >= 1. Planning is serialised across threads (FFTW's planner is
// not thread-safe); executing a plan is not, so plans on many threads transform at once.
class RealFft {
 public:
  explicit RealFft(std::size_t n = 0);
  ~RealFft();
  RealFft(RealFft&&) noexcept;
  RealFft& operator=(RealFft&&) noexcept;
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  // Plans for n values; replans only when n changes.
  void reset(std::size_t n);
  std::size_t size() const { return n_; }
  // x: size() values; X: size() / 2 + 1 values. Throws std::invalid_argument on other sizes.
  void forward(std::span<const double> x, std::span<std::complex<double>> X) const;

 private:
  struct Plan;
  std::size_t n_ = 0;
  std::unique_ptr<Plan> plan_;
};

}  // namespace blocksim::analysis
