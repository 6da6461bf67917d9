#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;

TEST(DerivativeBlock, OutputAndStateRateAreTheFilterEquations) {
  BlockHarness h(make_block("derivative", "{tau: 0.1}"), {1});
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  h.x()[0] = 0.25;
  h.set_input(0, {1});
  EXPECT_DOUBLE_EQ(h.outputs(0)[0], 7.5);      // (1 - 0.25)/0.1
  EXPECT_DOUBLE_EQ(h.derivatives(0)[0], 7.5);  // same
}

// s/(tau s + 1) driven by the ramp u = t from x = 0 gives y = 1 - exp(-t/tau): integrated here with RK4
// through the block's own derivatives, compared with that closed form.
TEST(DerivativeBlock, RampResponseMatchesTheClosedForm) {
  const double tau = 0.1, h_step = 1e-3;
  BlockHarness h(make_block("derivative", "{tau: 0.1}"), {1});
  auto f = [&](double t, double x) {
    h.x()[0] = x;
    h.set_input(0, {t});
    return h.derivatives(t)[0];
  };
  double x = 0, t = 0;
  for (int k = 0; k < 500; ++k) {
    const double k1 = f(t, x), k2 = f(t + h_step / 2, x + h_step / 2 * k1);
    const double k3 = f(t + h_step / 2, x + h_step / 2 * k2), k4 = f(t + h_step, x + h_step * k3);
    x += h_step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h_step;
  }
  h.x()[0] = x;
  h.set_input(0, {t});
  EXPECT_NEAR(h.outputs(t)[0], 1 - std::exp(-t / tau), 1e-10);
}

TEST(DerivativeBlock, VectorInputAndX0) {
  BlockHarness h(make_block("derivative", "{tau: 0.5, x0: [1, 2]}"), {2});
  EXPECT_EQ(h.x(), (std::vector<double>{1, 2}));
  h.set_input(0, {1, 3});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0, 2}));
}

TEST(DerivativeBlock, TauMustBePositiveAndIsRequired) {
  expect_input_errors("derivative", {"{tau: 0}", "{tau: -0.1}", "{}"});
}

}  // namespace
}  // namespace blocksim
