#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// Two states, two inputs, one output, with D: every entry written out in the loop below.
TEST(DiscreteStateSpaceBlock, FollowsTheStateEquationsFromX0) {
  BlockHarness h(
      make_block("discrete_state_space",
                 "{A: [[0.9, 0.1], [-0.2, 0.7]], B: [[1, 0], [0.5, -1]], C: [[1, 2]], D: [[0, 0.3]], "
                 "x0: [1, -1]}"),
      {2}, 0.5);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  ASSERT_EQ(h.output_width(0), 1);
  double x1 = 1, x2 = -1;
  for (int k = 0; k < 25; ++k) {
    const double u1 = 0.1 * k, u2 = k % 2 == 0 ? 1.0 : -1.0;
    h.set_input(0, {u1, u2});
    EXPECT_NEAR(h.hit(0.5 * k)[0], x1 + 2 * x2 + 0.3 * u2, 1e-13) << "hit " << k;
    const double n1 = 0.9 * x1 + 0.1 * x2 + u1, n2 = -0.2 * x1 + 0.7 * x2 + 0.5 * u1 - u2;
    x1 = n1, x2 = n2;
  }
}

// D = 0: no feedthrough; x[k+1] = 0.5 x[k] + u[k], y = 4 x: the step response 4 (1 - 0.5^k) / 0.5.
TEST(DiscreteStateSpaceBlock, ScalarStepResponseIsTheGeometricSum) {
  BlockHarness h(make_block("discrete_state_space", "{A: 0.5, B: 1, C: 4}"), {1}, 1);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  h.set_input(0, {1});
  for (int k = 0; k < 20; ++k) {
    EXPECT_NEAR(h.hit(k)[0], 4 * (1 - std::pow(0.5, k)) / 0.5, 1e-13) << "hit " << k;
  }
}

TEST(DiscreteStateSpaceBlock, MismatchedMatricesAreInputErrors) {
  EXPECT_TRUE(refused_with("discrete_state_space", "{A: [[1, 0]], B: 1, C: 1}", {1}, "must be square"));
  EXPECT_TRUE(refused_with("discrete_state_space", "{A: [[1, 0], [0, 1]], B: [1, 1], C: [[1, 0]]}", {1},
                           "write a column as"));
  EXPECT_TRUE(refused_with("discrete_state_space", "{A: 1, B: 1, C: 1, D: [[1, 2]]}", {1}, "must be 1x1"));
  EXPECT_TRUE(refused_with("discrete_state_space", "{A: 1, B: 1, C: 1}", {2}, "input u has width 2"));
  EXPECT_TRUE(refused_with("discrete_state_space", "{A: 1, B: 1, C: 1, x0: [1, 2]}", {1}, "x0"));
}

}  // namespace
}  // namespace blocksim
