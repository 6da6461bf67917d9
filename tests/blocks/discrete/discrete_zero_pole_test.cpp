#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

double at(const std::vector<double>& v, int i) {
  return i < 0 ? 0.0 : v[static_cast<size_t>(i)];
}

// gain/(z - p): the impulse response is gain p^(k-1) for k >= 1.
TEST(DiscreteZeroPoleBlock, OnePoleImpulseResponseIsGeometric) {
  BlockHarness h(make_block("discrete_zero_pole", "{poles: [0.8], gain: 3}"), {1}, 1);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  for (int k = 0; k < 15; ++k) {
    h.set_input(0, {k == 0 ? 1.0 : 0.0});
    EXPECT_NEAR(h.hit(k)[0], k == 0 ? 0.0 : 3 * std::pow(0.8, k - 1), 1e-14) << "hit " << k;
  }
}

// 0.1 (z - 0.5) / ((z - 0.9)(z - 0.6 - 0.3j)(z - 0.6 + 0.3j)), expanded by hand:
// den = (z - 0.9)(z^2 - 1.2 z + 0.45) = z^3 - 2.1 z^2 + 1.53 z - 0.405, num = 0.1 z - 0.05, so
// y[k] = 2.1 y[k-1] - 1.53 y[k-2] + 0.405 y[k-3] + 0.1 u[k-2] - 0.05 u[k-3].
TEST(DiscreteZeroPoleBlock, ConjugatePairFollowsTheExpandedDifferenceEquation) {
  BlockHarness h(make_block("discrete_zero_pole", "{zeros: [0.5], poles: [[0.9, 0], [0.6, 0.3]], gain: 0.1}"),
                 {1}, 1);
  EXPECT_EQ(h.z().size(), 3u);
  std::vector<double> u, y;
  for (int k = 0; k < 40; ++k) {
    u.push_back(std::sin(0.7 * k) + (k == 0 ? 1.0 : 0.0));
    y.push_back(2.1 * at(y, k - 1) - 1.53 * at(y, k - 2) + 0.405 * at(y, k - 3) + 0.1 * at(u, k - 2) -
                0.05 * at(u, k - 3));
    h.set_input(0, {u[k]});
    EXPECT_NEAR(h.hit(k)[0], y[k], 1e-12) << "hit " << k;
  }
}

// As many zeros as poles: direct feedthrough, and the DC gain is gain Π(1 - z_i)/Π(1 - p_i).
TEST(DiscreteZeroPoleBlock, BiproperSettlesOnItsDcGain) {
  BlockHarness h(make_block("discrete_zero_pole", "{zeros: [-0.5], poles: [0.5], gain: 2}"), {1}, 1);
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  h.set_input(0, {1});
  double y = 0;
  for (int k = 0; k < 200; ++k) y = h.hit(k)[0];
  EXPECT_NEAR(y, 2 * 1.5 / 0.5, 1e-12);
}

TEST(DiscreteZeroPoleBlock, ImproperAndMalformedRootsAreInputErrors) {
  EXPECT_TRUE(refused_with("discrete_zero_pole", "{zeros: [0.1, 0.2], poles: [0.5]}", {1},
                           "has 2 zeros but poles has only 1"));
  EXPECT_TRUE(refused_with("discrete_zero_pole", "{poles: [[0.5, 0.1, 0]]}", {1}, "rows [re, im]"));
  EXPECT_TRUE(refused_with("discrete_zero_pole", "{poles: [0.5]}", {2}, "is SISO"));
}

}  // namespace
}  // namespace blocksim
