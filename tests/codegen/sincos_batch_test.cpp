// codegen::sincos_batch against std::sin / std::cos: within a few ulp over the angles a joint takes and far
// beyond, exact at 0, the library's own values past kSincosBatchRange and for non-finite angles, and the
// per-thread reuse of the last batch never returns another batch's values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "codegen/sincos_batch.hpp"

namespace blocksim::codegen {
namespace {

// |got - want| in units of the last place of want (of 1 for |want| < 1: sin near a multiple of pi is compared
// at the scale of the function's range, as the dynamics use it).
double ulps(double got, double want) {
  const double scale = std::max(std::abs(want), 1.0);
  return std::abs(got - want) / (scale * std::numeric_limits<double>::epsilon());
}

template <int N>
void expect_close(const double (&x)[N], double max_ulps) {
  double s[N], c[N];
  sincos_batch(x, s, c);
  for (int i = 0; i < N; ++i) {
    EXPECT_LE(ulps(s[i], std::sin(x[i])), max_ulps) << "sin " << x[i];
    EXPECT_LE(ulps(c[i], std::cos(x[i])), max_ulps) << "cos " << x[i];
  }
}

TEST(SincosBatch, AgreesWithTheLibraryToAFewUlpOverRandomAngles) {
  std::mt19937_64 rng(11);
  for (double range : {1.0, 4.0, 20.0, 1000.0, kSincosBatchRange}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int k = 0; k < 20000; ++k) {
      const double x[6] = {u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
      expect_close(x, 2.0);
    }
  }
}

TEST(SincosBatch, IsExactAtZeroAndCloseAtTheQuadrantBoundaries) {
  double s[5], c[5];
  const double x[5] = {0.0, std::numbers::pi / 2, std::numbers::pi, -std::numbers::pi / 2,
                       3 * std::numbers::pi / 4};
  sincos_batch(x, s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_NEAR(s[1], 1.0, 1e-16);
  EXPECT_NEAR(c[2], -1.0, 1e-16);
  EXPECT_NEAR(s[3], -1.0, 1e-16);
  expect_close(x, 2.0);
  // Angles on both sides of each multiple of pi/4, where the reduction switches quadrant.
  for (int k = -16; k <= 16; ++k) {
    const double b = k * std::numbers::pi / 4;
    const double y[3] = {std::nextafter(b, -1e9), b, std::nextafter(b, 1e9)};
    expect_close(y, 2.0);
  }
}

TEST(SincosBatch, GivesTheLibraryValuesBeyondItsRangeAndForNonFiniteAngles) {
  const double inf = std::numeric_limits<double>::infinity();
  const double x[4] = {1e6, -3e9, 0.5, 1e300};
  double s[4], c[4];
  sincos_batch(x, s, c);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s[i], std::sin(x[i]));
    EXPECT_EQ(c[i], std::cos(x[i]));
  }
  const double bad[2] = {std::numeric_limits<double>::quiet_NaN(), inf};
  double sb[2], cb[2];
  sincos_batch(bad, sb, cb);
  EXPECT_TRUE(std::isnan(sb[0]) && std::isnan(cb[0]) && std::isnan(sb[1]) && std::isnan(cb[1]));
}

TEST(SincosBatch, ReusesOnlyTheSameAnglesToTheBit) {
  const double a[3] = {0.1, 0.2, 0.3};
  const double b[3] = {0.1, 0.2, std::nextafter(0.3, 1.0)};
  double s1[3], c1[3], s2[3], c2[3], s3[3], c3[3];
  sincos_batch(a, s1, c1);
  sincos_batch(b, s2, c2);  // differs from the kept batch in the last bit of one angle
  sincos_batch(a, s3, c3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s1[i], s3[i]);
    EXPECT_EQ(c1[i], c3[i]);
    EXPECT_LE(ulps(s2[i], std::sin(b[i])), 2.0);
  }
  EXPECT_NE(s2[2], s1[2]);
}

}  // namespace
}  // namespace blocksim::codegen
