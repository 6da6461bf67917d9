// The radix-2 FFT against the O(N²) definition of the DFT.
#include "analysis/fft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace blocksim::metrics {
namespace {

std::vector<std::complex<double>> naive_dft(const std::vector<std::complex<double>>& x) {
  const size_t n = x.size();
  std::vector<std::complex<double>> out(n);
  for (size_t k = 0; k < n; ++k)
    for (size_t j = 0; j < n; ++j)
      out[k] += x[j] * std::polar(1.0, -2 * std::numbers::pi * static_cast<double>(j * k % n) /
                                           static_cast<double>(n));
  return out;
}

TEST(Fft, NextPow2) {
  EXPECT_EQ(next_pow2(0), 1u);
  EXPECT_EQ(next_pow2(1), 1u);
  EXPECT_EQ(next_pow2(5), 8u);
  EXPECT_EQ(next_pow2(1024), 1024u);
  EXPECT_EQ(next_pow2(1025), 2048u);
}

TEST(Fft, MatchesDefinitionOnRandomData) {
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  for (size_t n : {1u, 2u, 4u, 64u, 1024u}) {
    std::vector<std::complex<double>> x(n);
    for (auto& v : x) v = {nd(rng), nd(rng)};
    const auto expect = naive_dft(x);
    FftPlan plan(n);
    plan.forward(x);
    for (size_t k = 0; k < n; ++k) {
      EXPECT_NEAR(x[k].real(), expect[k].real(), 1e-9 * std::sqrt(double(n))) << "n=" << n << " k=" << k;
      EXPECT_NEAR(x[k].imag(), expect[k].imag(), 1e-9 * std::sqrt(double(n))) << "n=" << n << " k=" << k;
    }
  }
}

TEST(Fft, CosineLandsInItsTwoBins) {
  const size_t n = 256, m = 5;
  std::vector<std::complex<double>> x(n);
  for (size_t j = 0; j < n; ++j) x[j] = std::cos(2 * std::numbers::pi * double(m * j) / double(n));
  FftPlan(n).forward(x);
  for (size_t k = 0; k < n; ++k) {
    const double expect = (k == m || k == n - m) ? n / 2.0 : 0.0;
    EXPECT_NEAR(std::abs(x[k]), expect, 1e-10) << k;
  }
}

TEST(Fft, RejectsSizesThatAreNotPowersOfTwo) {
  EXPECT_THROW(FftPlan(12), std::invalid_argument);
  FftPlan plan(8);
  std::vector<std::complex<double>> x(4);
  EXPECT_THROW(plan.forward(x), std::invalid_argument);
}

}  // namespace
}  // namespace blocksim::metrics
