#include <gtest/gtest.h>

#include <vector>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// An input sequence with no pattern a wrong recurrence could match by accident.
double u_at(int k) {
  return (k % 3 == 0 ? 1.0 : -0.5) + 0.1 * k;
}

// 1/(z - 0.5): y[k] = 0.5 y[k-1] + u[k-1], y[0] = 0.
TEST(DiscreteTransferFcnBlock, FirstOrderFollowsItsDifferenceEquation) {
  BlockHarness h(make_block("discrete_transfer_fcn", "{num: [1], den: [1, -0.5]}"), {1}, 0.1);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  double y = 0, u_prev = 0;
  for (int k = 0; k < 20; ++k) {
    if (k > 0) y = 0.5 * y + u_prev;
    h.set_input(0, {u_at(k)});
    EXPECT_NEAR(h.hit(0.1 * k)[0], y, 1e-14) << "hit " << k;
    u_prev = u_at(k);
  }
}

// (2 z^2 - z + 0.5)/(2 z^2 + 0.6 z - 0.4), biproper, den not monic: dividing by 2,
// y[k] = u[k] - 0.5 u[k-1] + 0.25 u[k-2] - 0.3 y[k-1] + 0.2 y[k-2].
TEST(DiscreteTransferFcnBlock, BiproperSecondOrderFollowsItsDifferenceEquation) {
  BlockHarness h(make_block("discrete_transfer_fcn", "{num: [2, -1, 0.5], den: [2, 0.6, -0.4]}"), {1}, 1);
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  EXPECT_EQ(h.z().size(), 2u);
  std::vector<double> u, y;
  for (int k = 0; k < 30; ++k) {
    u.push_back(u_at(k));
    const auto at = [](const std::vector<double>& v, int i) {
      return i < 0 ? 0.0 : v[static_cast<size_t>(i)];
    };
    y.push_back(u[k] - 0.5 * at(u, k - 1) + 0.25 * at(u, k - 2) - 0.3 * at(y, k - 1) + 0.2 * at(y, k - 2));
    h.set_input(0, {u[k]});
    EXPECT_NEAR(h.hit(k)[0], y[k], 1e-13) << "hit " << k;
  }
}

// A leading zero in num is only a lower degree: [0, 1]/[1, -1] is 1/(z - 1), an accumulator of u[k-1].
TEST(DiscreteTransferFcnBlock, LeadingZeroInNumIsALowerDegree) {
  BlockHarness h(make_block("discrete_transfer_fcn", "{num: [0, 1], den: [1, -1]}"), {1}, 1);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  double sum = 0;
  for (int k = 0; k < 5; ++k) {
    h.set_input(0, {u_at(k)});
    EXPECT_NEAR(h.hit(k)[0], sum, 1e-14);
    sum += u_at(k);
  }
}

TEST(DiscreteTransferFcnBlock, AConstantIsAGain) {
  BlockHarness h(make_block("discrete_transfer_fcn", "{num: 3, den: 2}"), {1}, 1);
  EXPECT_EQ(h.z().size(), 0u);
  h.set_input(0, {4});
  EXPECT_EQ(h.hit(0)[0], 6);
}

TEST(DiscreteTransferFcnBlock, BadCoefficientsAndWidthsAreInputErrors) {
  EXPECT_TRUE(refused_with("discrete_transfer_fcn", "{num: [1, 0, 0], den: [1, 1]}", {1},
                           "has degree 2, above the degree 1 of den"));
  EXPECT_TRUE(
      refused_with("discrete_transfer_fcn", "{num: [1], den: [0, 1, 0.5]}", {1}, "zero leading coefficient"));
  EXPECT_TRUE(refused_with("discrete_transfer_fcn", "{num: [1], den: [0, 0]}", {1}, "must not be zero"));
  EXPECT_TRUE(refused_with("discrete_transfer_fcn", "{}", {2}, "is SISO but input u has width 2"));
}

}  // namespace
}  // namespace blocksim
