// The real-input FFT (FFTW) against the O(N²) definition of the DFT.
#include "analysis/fft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace blocksim::analysis {
namespace {

// X_k = Σ x_j exp(−2πi jk/n), k = 0 … n/2.
std::vector<std::complex<double>> naive_dft(const std::vector<double>& x) {
  const size_t n = x.size();
  std::vector<std::complex<double>> out(n / 2 + 1);
  for (size_t k = 0; k <= n / 2; ++k)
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

TEST(Fft, MatchesDefinitionOnRandomDataOfAnySize) {
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  for (size_t n : {1u, 2u, 3u, 12u, 64u, 1000u, 1024u}) {
    std::vector<double> x(n);
    for (auto& v : x) v = nd(rng);
    const auto expect = naive_dft(x);
    std::vector<std::complex<double>> X(n / 2 + 1);
    RealFft(n).forward(x, X);
    for (size_t k = 0; k <= n / 2; ++k) {
      EXPECT_NEAR(X[k].real(), expect[k].real(), 1e-9 * std::sqrt(double(n))) << "n=" << n << " k=" << k;
      EXPECT_NEAR(X[k].imag(), expect[k].imag(), 1e-9 * std::sqrt(double(n))) << "n=" << n << " k=" << k;
    }
  }
}

TEST(Fft, CosineLandsInItsBin) {
  const size_t n = 256, m = 5;
  std::vector<double> x(n);
  for (size_t j = 0; j < n; ++j) x[j] = std::cos(2 * std::numbers::pi * double(m * j) / double(n));
  std::vector<std::complex<double>> X(n / 2 + 1);
  RealFft(n).forward(x, X);
  for (size_t k = 0; k <= n / 2; ++k) {
    const double expect = k == m ? n / 2.0 : 0.0;
    EXPECT_NEAR(std::abs(X[k]), expect, 1e-10) << k;
  }
}

TEST(Fft, ReplansOnlyForAnotherSizeAndRefusesWrongSizes) {
  RealFft plan(8);
  std::vector<double> x(8, 1.0);
  std::vector<std::complex<double>> X(5);
  plan.forward(x, X);
  EXPECT_EQ(X[0], std::complex<double>(8, 0));
  plan.reset(8);
  EXPECT_EQ(plan.size(), 8u);
  std::vector<double> short_x(4);
  EXPECT_THROW(plan.forward(short_x, X), std::invalid_argument);
  std::vector<std::complex<double>> short_X(4);
  EXPECT_THROW(plan.forward(x, short_X), std::invalid_argument);
  EXPECT_THROW(RealFft().forward({}, {}), std::invalid_argument);
}

// Tunings plan and transform on many threads at once: each gets the definition's values.
TEST(Fft, PlansAndTransformsOnManyThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::vector<int> wrong(8, 0);
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([i, &wrong] {
      const size_t n = 64 + static_cast<size_t>(i % 3);
      std::vector<double> x(n);
      for (size_t j = 0; j < n; ++j) x[j] = std::sin(0.1 * double(j * (i + 1)));
      const auto expect = naive_dft(x);
      std::vector<std::complex<double>> X(n / 2 + 1);
      for (int rep = 0; rep < 50; ++rep) {
        RealFft plan(n);
        plan.forward(x, X);
        for (size_t k = 0; k <= n / 2; ++k) wrong[static_cast<size_t>(i)] += std::abs(X[k] - expect[k]) > 1e-9;
      }
    });
  for (auto& t : threads) t.join();
  for (int w : wrong) EXPECT_EQ(w, 0);
}

}  // namespace
}  // namespace blocksim::analysis
