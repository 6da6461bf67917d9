// robot::encoder_reading against its definition, std::round(q / r) * r, bit for bit: random angles over the
// range a joint moves in, exact halves (ties round away from zero), signed zeros, and values beyond the
// fast path's range.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "robot/model.hpp"

namespace blocksim::robot {
namespace {

double definition(double q, double r) {
  return r > 0 ? std::round(q / r) * r : q;
}

void expect_same_bits(double q, double r) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(encoder_reading(q, r)),
            std::bit_cast<std::uint64_t>(definition(q, r)))
      << "q=" << q << " r=" << r;
}

TEST(EncoderReading, IsTheNearestMultipleBitForBitOverRandomAngles) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  const double r = 2 * 3.141592653589793 / (4000 * 62.6111);  // PUMA 560 joint 1
  for (int i = 0; i < 200000; ++i) expect_same_bits(angle(rng), r);
}

TEST(EncoderReading, RoundsHalvesAwayFromZeroAndKeepsTheSignOfZero) {
  // r = 0.25: q / r is exact, so these are exact halves and exact zeros.
  for (double q : {0.125, -0.125, 0.375, -0.375, 2.625, -2.625, 0.0, -0.0, 0.05, -0.05, 0.1249999999999999})
    expect_same_bits(q, 0.25);
  EXPECT_EQ(encoder_reading(0.125, 0.25), 0.25);
  EXPECT_EQ(encoder_reading(-0.125, 0.25), -0.25);
  EXPECT_TRUE(std::signbit(encoder_reading(-0.05, 0.25)));
}

TEST(EncoderReading, IsTheAngleItselfWithoutAnEncoderAndHandlesHugeAndNonFiniteValues) {
  EXPECT_EQ(encoder_reading(0.123456789, 0.0), 0.123456789);
  for (double q : {1e20, -1e20, 0x1p52 * 0.25, std::numeric_limits<double>::infinity()})
    expect_same_bits(q, 0.25);
  EXPECT_TRUE(std::isnan(encoder_reading(std::numeric_limits<double>::quiet_NaN(), 0.25)));
}

}  // namespace
}  // namespace blocksim::robot
