#include "analysis/fft.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace blocksim::metrics {

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

void FftPlan::reset(std::size_t n) {
  if (n == n_) return;
  if (n != 0 && (n & (n - 1)) != 0) throw std::invalid_argument("FftPlan: size must be a power of two");
  n_ = n;
  twiddle_.resize(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k) {
    const double a = -2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    twiddle_[k] = {std::cos(a), std::sin(a)};
  }
}

void FftPlan::forward(std::span<std::complex<double>> x) const {
  if (x.size() != n_) throw std::invalid_argument("FftPlan::forward: data size differs from the plan");
  const std::size_t n = n_;
  // Bit-reversal permutation.
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  // Butterflies: stage with blocks of `len`, twiddle stride n/len.
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2, stride = n / len;
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t j = 0; j < half; ++j) {
        const std::complex<double> u = x[start + j];
        const std::complex<double> v = x[start + j + half] * twiddle_[j * stride];
        x[start + j] = u + v;
        x[start + j + half] = u - v;
      }
    }
  }
}

}  // namespace blocksim::metrics
