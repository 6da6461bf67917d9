// Reference values: the xoshiro256** and SplitMix64 outputs published with the reference C implementations
// (state {1,2,3,4}; SplitMix64 seeds 0 and 1234567). The jump is checked against the 2^128-th power of the
// generator's GF(2) transition matrix, built here independently of the jump polynomial.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <set>

#include "tuning/pso/rng.hpp"

namespace blocksim::pso {
namespace {

TEST(SplitMix64, PublishedOutputs) {
  SplitMix64 zero(0);
  EXPECT_EQ(zero.next(), 0xe220a8397b1dcdafULL);
  SplitMix64 sm(1234567);
  EXPECT_EQ(sm.next(), 6457827717110365317ULL);
  EXPECT_EQ(sm.next(), 3203168211198807973ULL);
  EXPECT_EQ(sm.next(), 9817491932198370423ULL);
  EXPECT_EQ(sm.next(), 4593380528125082431ULL);
  EXPECT_EQ(sm.next(), 16408922859458223821ULL);
}

TEST(Xoshiro256ss, PublishedOutputsFromState1234) {
  Xoshiro256ss rng(Xoshiro256ss::State{1, 2, 3, 4});
  EXPECT_EQ(rng.next(), 11520ULL);
  EXPECT_EQ(rng.next(), 0ULL);
  EXPECT_EQ(rng.next(), 1509978240ULL);
  EXPECT_EQ(rng.next(), 1215971899390074240ULL);
}

TEST(Xoshiro256ss, SeedIsExpandedBySplitMix64) {
  SplitMix64 sm(42);
  const Xoshiro256ss::State expected{sm.next(), sm.next(), sm.next(), sm.next()};
  EXPECT_EQ(Xoshiro256ss::from_seed(42).state(), expected);
}

TEST(Xoshiro256ss, UniformIsInUnitIntervalOnA53BitGrid) {
  Xoshiro256ss rng = Xoshiro256ss::from_seed(3);
  double lo = 1.0, hi = 0.0, sum = 0.0;
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double scaled = u * 0x1.0p53;
    ASSERT_EQ(scaled, static_cast<double>(static_cast<std::uint64_t>(scaled)));
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
  EXPECT_NEAR(sum / n, 0.5, 0.005);  // standard error 0.0009
}

// The state transition of xoshiro256** is linear over GF(2): a 256x256 bit matrix, stored by columns.
using Vec = Xoshiro256ss::State;
using Matrix = std::array<Vec, 256>;

Vec mul(const Matrix& m, const Vec& v) {
  Vec out{};
  for (int j = 0; j < 256; ++j)
    if (v[j / 64] >> (j % 64) & 1)
      for (int k = 0; k < 4; ++k) out[k] ^= m[j][k];
  return out;
}

TEST(Xoshiro256ss, JumpAdvancesTwoToThe128Steps) {
  Matrix m{};
  for (int j = 0; j < 256; ++j) {
    Vec e{};
    e[j / 64] = std::uint64_t{1} << (j % 64);
    Xoshiro256ss g(e);
    g.next();
    m[j] = g.state();
  }
  for (int s = 0; s < 128; ++s) {  // m <- m^2, 128 times: m = T^(2^128)
    Matrix sq{};
    for (int j = 0; j < 256; ++j) sq[j] = mul(m, m[j]);
    m = sq;
  }
  Xoshiro256ss rng = Xoshiro256ss::from_seed(99);
  const Vec expected = mul(m, rng.state());
  rng.jump();
  EXPECT_EQ(rng.state(), expected);
}

TEST(ParticleStream, IsTheBaseStreamJumpedIndexTimes) {
  Xoshiro256ss base = Xoshiro256ss::from_seed(5);
  EXPECT_EQ(particle_stream(5, 0), base);
  base.jump();
  base.jump();
  EXPECT_EQ(particle_stream(5, 2), base);
  std::set<std::uint64_t> first;
  for (std::uint64_t i = 0; i < 20; ++i) first.insert(particle_stream(5, i).next());
  EXPECT_EQ(first.size(), 20u);
  EXPECT_NE(particle_stream(5, 0).next(), particle_stream(6, 0).next());
}

}  // namespace
}  // namespace blocksim::pso
