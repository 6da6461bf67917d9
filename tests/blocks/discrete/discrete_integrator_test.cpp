#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// Forward Euler with the block's period T: y[k] = x0 + T * (u[0] + … + u[k-1]).
TEST(DiscreteIntegratorBlock, ForwardEulerWithTheSamplePeriod) {
  const double T = 0.5;
  BlockHarness h(make_block("discrete_integrator", "{x0: 1}"), {1}, T);
  EXPECT_EQ(h.info().sample_time, SampleTime::Discrete);
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  for (int k = 0; k < 8; ++k) {
    h.set_input(0, {static_cast<double>(k)});  // u[k] = k: sum of u[0..k-1] = k(k-1)/2
    EXPECT_DOUBLE_EQ(h.hit(k * T)[0], 1 + T * k * (k - 1) / 2) << "hit " << k;
  }
}

TEST(DiscreteIntegratorBlock, LimitsClampTheState) {
  BlockHarness h(make_block("discrete_integrator", "{lower: [-1, -1], upper: [0.3, 10]}"), {2}, 0.1);
  h.set_input(0, {2, 2});
  for (int k = 0; k < 5; ++k) h.update(k * 0.1);  // unlimited: 1.0 each
  EXPECT_EQ(h.z()[0], 0.3);
  EXPECT_NEAR(h.z()[1], 1.0, 1e-15);
  EXPECT_EQ(h.outputs(0.5)[0], 0.3);
  h.set_input(0, {-1, 0});
  h.update(0.5);  // leaves the limit at once
  EXPECT_NEAR(h.z()[0], 0.2, 1e-15);
}

TEST(DiscreteIntegratorBlock, InconsistentParametersAreInputErrors) {
  EXPECT_THROW(BlockHarness(make_block("discrete_integrator", "{x0: 5, upper: 1}"), {1}, 0.1), InputError);
  EXPECT_THROW(BlockHarness(make_block("discrete_integrator", "{lower: 1, upper: -1}"), {1}, 0.1),
               InputError);
  EXPECT_THROW(BlockHarness(make_block("discrete_integrator", "{x0: [0, 0]}"), {3}, 0.1), InputError);
}

}  // namespace
}  // namespace blocksim
