// Torque metrics: peak, total variation of a square wave, high-frequency power share of known sinusoids.
#include "analysis/torque_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace blocksim::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TorqueMetrics, SquareWaveTotalVariation) {
  // ±2 Nm, 100 samples per half period at 1 kHz (5 Hz), t in [0, 1]: sign changes at samples 100, 200, …,
  // 1000.
  std::vector<double> t, tau;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i * 1e-3);
    tau.push_back((i / 100) % 2 == 0 ? 2.0 : -2.0);
  }
  const TorqueMetrics m = torque_metrics(t, tau);
  EXPECT_DOUBLE_EQ(m.peak_abs, 2);
  EXPECT_DOUBLE_EQ(m.total_variation, 10 * 4.0);
  EXPECT_NEAR(m.total_variation_per_s, 40.0, 1e-9);
  EXPECT_NEAR(m.sample_rate_hz, 1000, 1e-6);
}

TEST(TorqueMetrics, TwoCosinesSplitExactly) {
  // 1 s at 1024 Hz: N = 1024 needs no padding and 1 Hz and 20 Hz fall on bins. Centred cosines are even about
  // the middle of the record, so the linear detrend removes nothing. Share above 5 Hz = B²/(A²+B²).
  const double A = 3, B = 0.5, fs = 1024;
  std::vector<double> t, tau;
  for (int i = 0; i < 1024; ++i) {
    t.push_back(i / fs);
    const double c = t.back() - 1023 / (2 * fs);
    tau.push_back(A * std::cos(2 * kPi * 1 * c) + B * std::cos(2 * kPi * 20 * c));
  }
  const TorqueMetrics m = torque_metrics(t, tau, {5.0});
  EXPECT_NEAR(m.hf_power_share, B * B / (A * A + B * B), 1e-9);
}

// A sine of a non-bin frequency leaks (the record is finite, rectangular window). The fraction of a sinc²
// lobe beyond Δf from its centre is about 1/(2π²·Δf·T); these tests allow twice that.
TEST(TorqueMetrics, LowSineHasAlmostNoHighFrequencyPower) {
  const double f0 = 1.3, fc = 5, T = 10, fs = 500;
  std::vector<double> t, tau;
  for (int i = 0; i <= int(T * fs); ++i) {
    t.push_back(i / fs);
    tau.push_back(4 * std::sin(2 * kPi * f0 * t.back() + 0.3));
  }
  const TorqueMetrics m = torque_metrics(t, tau, {fc});
  EXPECT_LT(m.hf_power_share, 2 / (2 * kPi * kPi * (fc - f0) * T));
  EXPECT_GE(m.hf_power_share, 0);
  EXPECT_NEAR(m.peak_abs, 4, 1e-3);
}

TEST(TorqueMetrics, HighSineIsAlmostAllHighFrequencyPower) {
  const double f0 = 23.7, fc = 5, T = 2, fs = 1000;
  std::vector<double> t, tau;
  for (int i = 0; i <= int(T * fs); ++i) {
    t.push_back(i / fs);
    tau.push_back(std::sin(2 * kPi * f0 * t.back()));
  }
  const TorqueMetrics m = torque_metrics(t, tau, {fc});
  EXPECT_GT(m.hf_power_share, 1 - 2 / (2 * kPi * kPi * (f0 - fc) * T));
  EXPECT_LE(m.hf_power_share, 1);
  // The same signal against a cut-off above it keeps almost nothing.
  EXPECT_LT(torque_metrics(t, tau, {60.0}).hf_power_share, 2 / (2 * kPi * kPi * (60 - f0) * T));
}

TEST(TorqueMetrics, StraightLineHasNoHighFrequencyPower) {
  std::vector<double> t, ramp, flat;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i * 1e-3);
    ramp.push_back(5 + 3 * t.back());
    flat.push_back(7.5);
  }
  const TorqueMetrics r = torque_metrics(t, ramp);
  EXPECT_EQ(r.hf_power_share, 0);
  EXPECT_NEAR(r.total_variation_per_s, 3, 1e-9);
  EXPECT_NEAR(r.peak_abs, 8, 1e-12);
  const TorqueMetrics f = torque_metrics(t, flat);
  EXPECT_EQ(f.hf_power_share, 0);
  EXPECT_EQ(f.total_variation, 0);
}

TEST(TorqueMetrics, NonUniformTimesAreResampled) {
  // The two-cosine signal logged at jittered times: after linear resampling the split stays close to exact.
  const double A = 1, B = 1, fs = 1024;
  std::vector<double> t, tau;
  for (int i = 0; i < 1024; ++i) {
    const double ti = (i + ((i % 2 && i < 1023) ? 0.3 : 0.0)) / fs;
    t.push_back(ti);
    const double c = ti - 1023 / (2 * fs);
    tau.push_back(A * std::cos(2 * kPi * 1 * c) + B * std::cos(2 * kPi * 20 * c));
  }
  EXPECT_NEAR(torque_metrics(t, tau, {5.0}).hf_power_share, 0.5, 0.02);
}

TEST(TorqueMetrics, CutoffAtOrAboveNyquistGivesZero) {
  const std::vector<double> t{0, 0.1, 0.2, 0.3}, tau{1, -1, 1, -1};
  EXPECT_EQ(torque_metrics(t, tau, {5.0}).hf_power_share, 0);  // Nyquist is 5 Hz
  EXPECT_GT(torque_metrics(t, tau, {4.0}).hf_power_share, 0.5);
}

TEST(TorqueMetrics, WorkspaceIsReusable) {
  std::vector<double> t, tau;
  for (int i = 0; i < 1024; ++i) {
    t.push_back(i / 1024.0);
    tau.push_back(std::cos(2 * kPi * 20 * (t.back() - 1023 / 2048.0)));
  }
  TorqueWorkspace work;
  const double a = torque_metrics(t, tau, {5.0}, work).hf_power_share;
  const double b = torque_metrics(t, tau, {5.0}, work).hf_power_share;
  EXPECT_EQ(a, b);
  EXPECT_NEAR(a, 1, 1e-9);
}

TEST(TorqueMetrics, RejectsBadInput) {
  const std::vector<double> t{0, 1}, tau{1};
  EXPECT_THROW(torque_metrics(t, tau), std::invalid_argument);
  const std::vector<double> tau2{1, 2};
  EXPECT_THROW(torque_metrics(t, tau2, {0.0}), std::invalid_argument);
  const std::vector<double> same{1, 1};
  EXPECT_TRUE(std::isnan(torque_metrics(same, tau2).total_variation_per_s));
}

}  // namespace
}  // namespace blocksim::analysis
