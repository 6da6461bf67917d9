#include <gtest/gtest.h>

#include <vector>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

double u_at(int k) {
  return (k % 4 == 1 ? 2.0 : -0.25) + 0.05 * k * k;
}
double at(const std::vector<double>& v, int i) {
  return i < 0 ? 0.0 : v[static_cast<size_t>(i)];
}

// (1 + 0.5 z^-1)/(2 - 0.4 z^-1 + 0.1 z^-2): 2 y[k] = u[k] + 0.5 u[k-1] + 0.4 y[k-1] - 0.1 y[k-2].
TEST(DiscreteFilterBlock, IirFollowsItsDifferenceEquation) {
  BlockHarness h(make_block("discrete_filter", "{num: [1, 0.5], den: [2, -0.4, 0.1]}"), {1}, 0.01);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  std::vector<double> u, y;
  for (int k = 0; k < 30; ++k) {
    u.push_back(u_at(k));
    y.push_back((u[k] + 0.5 * at(u, k - 1) + 0.4 * at(y, k - 1) - 0.1 * at(y, k - 2)) / 2);
    h.set_input(0, {u[k]});
    EXPECT_NEAR(h.hit(0.01 * k)[0], y[k], 1e-13) << "hit " << k;
  }
}

// num longer than den: an FIR filter y[k] = u[k] - 2 u[k-1] + 3 u[k-3].
TEST(DiscreteFilterBlock, FirFollowsItsTaps) {
  BlockHarness h(make_block("discrete_filter", "{num: [1, -2, 0, 3], den: [1]}"), {1}, 1);
  EXPECT_EQ(h.z().size(), 3u);
  std::vector<double> u;
  for (int k = 0; k < 20; ++k) {
    u.push_back(u_at(k));
    h.set_input(0, {u[k]});
    EXPECT_NEAR(h.hit(k)[0], u[k] - 2 * at(u, k - 1) + 3 * at(u, k - 3), 1e-12) << "hit " << k;
  }
}

// b0 = 0: a pure delay in front, no direct feedthrough. z^-1/(1 - 0.5 z^-1): y[k] = 0.5 y[k-1] + u[k-1].
TEST(DiscreteFilterBlock, ZeroB0HasNoFeedthrough) {
  BlockHarness h(make_block("discrete_filter", "{num: [0, 1], den: [1, -0.5]}"), {1}, 1);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  double y = 0;
  for (int k = 0; k < 10; ++k) {
    h.set_input(0, {u_at(k)});
    EXPECT_NEAR(h.hit(k)[0], y, 1e-13);
    y = 0.5 * y + u_at(k);
  }
}

TEST(DiscreteFilterBlock, ZeroA0AndWidthsAreInputErrors) {
  EXPECT_TRUE(refused_with("discrete_filter", "{num: [1], den: [0, 1]}", {1}, "would need future inputs"));
  EXPECT_TRUE(refused_with("discrete_filter", "{num: [1], den: [0, 0]}", {1}, "must not be zero"));
  EXPECT_TRUE(refused_with("discrete_filter", "{}", {3}, "is SISO but input u has width 3"));
}

}  // namespace
}  // namespace blocksim
