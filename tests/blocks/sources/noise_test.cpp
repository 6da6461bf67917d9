#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;

// One value per sample hit, as the simulator drives a discrete block: outputs() then update().
std::vector<std::vector<double>> run(BlockHarness& h, int hits, double period) {
  std::vector<std::vector<double>> out;
  for (int k = 0; k < hits; ++k) {
    out.push_back(h.hit(k * period));
  }
  return out;
}

struct Moments {
  double mean = 0, variance = 0;
};
Moments moments(const std::vector<std::vector<double>>& s, size_t j) {
  Moments m;
  for (const auto& v : s) m.mean += v[j];
  m.mean /= static_cast<double>(s.size());
  for (const auto& v : s) m.variance += (v[j] - m.mean) * (v[j] - m.mean);
  m.variance /= static_cast<double>(s.size() - 1);
  return m;
}

constexpr int kN = 40000;

// Simulink's Band-Limited White Noise: samples of variance power/Ts. The bounds are 6 standard errors
// (mean: sqrt(var/N); variance: var*sqrt(2/N), 4.2 %), so a fixed seed never flakes, while a missing or
// squared 1/Ts scaling (off by a factor 100 or more here) cannot pass.
TEST(NoiseBlock, SampleVarianceIsNoisePowerOverSampleTime) {
  for (double ts : {0.01, 0.001}) {
    BlockHarness h(make_block("noise", "{variance: 0.5, seed: 7}"), {}, ts);
    const auto s = run(h, kN, ts);
    const double expected = 0.5 / ts;
    const Moments m = moments(s, 0);
    EXPECT_NEAR(m.mean, 0.0, 6 * std::sqrt(expected / kN)) << "Ts " << ts;
    EXPECT_NEAR(m.variance / expected, 1.0, 6 * std::sqrt(2.0 / kN)) << "Ts " << ts;
  }
}

// A uniform or otherwise non-Gaussian generator of the right variance fails this: the share of samples
// within one standard deviation is 68.27 % for a Gaussian (57.7 % for a uniform).
TEST(NoiseBlock, SamplesAreGaussian) {
  BlockHarness h(make_block("noise", "{variance: 1, seed: 3}"), {}, 1.0);
  const auto s = run(h, kN, 1.0);
  int inside = 0;
  for (const auto& v : s) inside += std::abs(v[0]) < 1.0 ? 1 : 0;
  const double p = 0.682689492137;
  EXPECT_NEAR(inside / static_cast<double>(kN), p, 6 * std::sqrt(p * (1 - p) / kN));
}

TEST(NoiseBlock, SuccessiveSamplesAreUncorrelated) {
  BlockHarness h(make_block("noise", "{variance: 1, seed: 11}"), {}, 1.0);
  const auto s = run(h, kN, 1.0);
  double c = 0, v = 0;
  for (int k = 0; k + 1 < kN; ++k) c += s[k][0] * s[k + 1][0];
  for (int k = 0; k < kN; ++k) v += s[k][0] * s[k][0];
  EXPECT_NEAR(c / v, 0.0, 6 / std::sqrt(kN));
}

TEST(NoiseBlock, VectorVarianceGivesIndependentComponents) {
  BlockHarness h(make_block("noise", "{variance: [1, 4]}"), {}, 1.0);
  ASSERT_EQ(h.output_width(0), 2);
  const auto s = run(h, kN, 1.0);
  const Moments a = moments(s, 0), b = moments(s, 1);
  EXPECT_NEAR(a.variance, 1.0, 6 * std::sqrt(2.0 / kN));
  EXPECT_NEAR(b.variance / 4.0, 1.0, 6 * std::sqrt(2.0 / kN));
  double c = 0;
  for (const auto& v : s) c += v[0] * v[1];
  EXPECT_NEAR(c / kN / std::sqrt(a.variance * b.variance), 0.0, 6 / std::sqrt(kN));
}

// The whole stream state is the sample index in z: restoring z replays the stream bit for bit, which is
// what a Context reset relies on. Between hits (no update) the output does not change.
TEST(NoiseBlock, StreamLivesInDiscreteStateAndReplaysAfterReset) {
  BlockHarness h(make_block("noise", "{variance: 2, seed: 5}"), {}, 0.1);
  ASSERT_EQ(h.z().size(), 1u);
  EXPECT_EQ(h.z()[0], 0.0);
  const auto first = run(h, 100, 0.1);
  EXPECT_EQ(h.z()[0], 100.0);
  EXPECT_EQ(h.outputs(10.0), h.outputs(10.05));  // no hit in between: same sample
  h.z()[0] = 0;                                  // what initialize() does on reset
  EXPECT_EQ(run(h, 100, 0.1), first);
  BlockHarness other(make_block("noise", "{variance: 2, seed: 5}"), {}, 0.1);
  EXPECT_EQ(run(other, 100, 0.1), first);
}

TEST(NoiseBlock, SeedsGiveDifferentStreams) {
  BlockHarness a(make_block("noise", "{seed: 1}"), {}, 0.1);
  BlockHarness b(make_block("noise", "{seed: 2}"), {}, 0.1);
  const auto sa = run(a, 50, 0.1), sb = run(b, 50, 0.1);
  int equal = 0;
  for (int k = 0; k < 50; ++k) equal += sa[k] == sb[k] ? 1 : 0;
  EXPECT_EQ(equal, 0);
}

TEST(NoiseBlock, NeedsABlockSampleTime) {
  BlockHarness h(make_block("noise", "{}"), {}, 0.1);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
}

TEST(NoiseBlock, BadParametersAreInputErrors) {
  expect_input_errors("noise", {"{variance: -1}", "{seed: 1.5}"});
}

}  // namespace
}  // namespace blocksim
