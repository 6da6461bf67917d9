#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// The step response of a zero_pole block, dopri5 at tight tolerances, logged every 0.05 s to t = 8.
void expect_step_response(const std::string& params, double (*exact)(double)) {
  testing::TempDir dir;
  auto d = testing::load_text(dir, R"(name: zp
solver: {method: dopri5, t_end: 8.0, log_dt: 0.05, rtol: 1.0e-11, atol: 1.0e-13}
blocks:
  - {name: u, type: constant, params: {value: 1}}
  - {name: g, type: zero_pole, params: )" +
                                       params + R"(}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y]}}
connections: [u -> g, g -> scope.u1]
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t"), y = testing::column(ctx, "scope", "y");
  ASSERT_EQ(t.size(), 161u);
  double worst = 0;
  for (size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::abs(y[i] - exact(t[i])));
  EXPECT_LT(worst, 1e-8) << params;
}

// 2 (s + 3)/((s + 1)(s + 2)) times 1/s in partial fractions: 3/s - 4/(s + 1) + 1/(s + 2).
TEST(ZeroPoleBlock, RealPolesStepResponseIsItsPartialFractions) {
  expect_step_response("{zeros: [-3], poles: [-1, -2], gain: 2}",
                       [](double t) { return 3 - 4 * std::exp(-t) + std::exp(-2 * t); });
}

// 1.25/((s + 0.5)^2 + 1), poles -0.5 ± j: y = 1 - e^(-t/2) (cos t + 0.5 sin t).
TEST(ZeroPoleBlock, ConjugatePairStepResponseIsTheDampedCosine) {
  expect_step_response("{poles: [[-0.5, 1]], gain: 1.25}",
                       [](double t) { return 1 - std::exp(-0.5 * t) * (std::cos(t) + 0.5 * std::sin(t)); });
}

// (s + 1)/(s + 4): feedthrough 1 at t = 0, then 1/4 + (3/4) e^(-4t).
TEST(ZeroPoleBlock, BiproperHasFeedthroughAndSettlesOnItsDcGain) {
  BlockHarness h(make_block("zero_pole", "{zeros: [-1], poles: [-4]}"), {1});
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  h.set_input(0, {1});
  EXPECT_EQ(h.outputs(0)[0], 1);
  expect_step_response("{zeros: [-1], poles: [-4]}", [](double t) { return 0.25 + 0.75 * std::exp(-4 * t); });
}

TEST(ZeroPoleBlock, ImproperAndWidthErrorsAreInputErrors) {
  EXPECT_TRUE(
      refused_with("zero_pole", "{zeros: [-1, -2], poles: [-3]}", {1}, "has 2 zeros but poles has only 1"));
  EXPECT_TRUE(refused_with("zero_pole", "{poles: [-1]}", {2}, "zero_pole is SISO but input u has width 2"));
  EXPECT_THROW(make_block("zero_pole", "{zeros: [-1]}"), InputError);  // poles are required
}

}  // namespace
}  // namespace blocksim
