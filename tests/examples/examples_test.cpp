// The shipped examples against closed forms and published values.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

std::string example(const std::string& name) {
  return std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/examples/" + name;
}

// m x'' + c x' + k x = u(t - 1): the underdamped step response, x = (1/k)(1 - e^(-z w t)(cos wd t +
// z/sqrt(1-z^2) sin wd t)).
TEST(Examples, MassSpringDamperMatchesTheClosedForm) {
  auto d = Diagram::load(example("mass_spring_damper.yaml"));
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const double m = 1.0, c = 0.5, k = 2.0;
  const double wn = std::sqrt(k / m), z = c / (2 * std::sqrt(k * m)), wd = wn * std::sqrt(1 - z * z);
  const auto t = testing::column(ctx, "scope", "t");
  const auto x = testing::column(ctx, "scope", "x");
  ASSERT_EQ(t.size(), 1001u);
  double worst = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double s = t[i] - 1.0;
    const double exact =
        s <= 0 ? 0.0
               : (1 / k) * (1 - std::exp(-z * wn * s) *
                                    (std::cos(wd * s) + z / std::sqrt(1 - z * z) * std::sin(wd * s)));
    worst = std::max(worst, std::abs(x[i] - exact));
  }
  EXPECT_LT(worst, 1e-7);
}

// The van der Pol limit cycle for mu = 1 has period T = 6.66328686 (e.g. Hairer, Nørsett & Wanner, Solving
// ODEs I, and Strogatz's tables; also the classic value quoted by Wolfram MathWorld "van der Pol Equation").
TEST(Examples, VanDerPolPeriodMatchesThePublishedValue) {
  auto d = Diagram::load(example("van_der_pol.yaml"));
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t");
  const auto x = testing::column(ctx, "scope", "x");
  std::vector<double> up;  // upward zero crossings, linearly interpolated
  for (size_t i = 1; i < t.size(); ++i) {
    if (x[i - 1] < 0 && x[i] >= 0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]));
  }
  ASSERT_GE(up.size(), 4u);
  const double period = (up.back() - up[up.size() - 3]) / 2;  // on the limit cycle (late crossings)
  EXPECT_NEAR(period, 6.6632868593, 1e-4);
}

// The multirate PI loop settles on the reference (integral action) and the sampled loop stays stable.
TEST(Examples, MultiratePiReachesTheReference) {
  auto d = Diagram::load(example("multirate_pi.yaml"));
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto y = testing::column(ctx, "scope", "y");
  EXPECT_NEAR(y.back(), 1.0, 0.01);
  EXPECT_LT(*std::max_element(y.begin(), y.end()), 1.3);
}

// The discrete PI as one discrete_transfer_fcn against the loop's recurrence at the hits (in the file).
TEST(Examples, DiscretePiTransferFunctionFollowsTheSampledRecurrence) {
  auto d = Diagram::load(example("discrete_pi.yaml"));
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto y = testing::column(ctx, "scope", "y"), u = testing::column(ctx, "scope", "u");
  ASSERT_EQ(y.size(), 201u);
  const double kp = 2, ki = 10, tau = 0.2, T = 0.01, r = 1, a = std::exp(-T / tau);
  double yk = 0, uk = 0, e_prev = 0, worst = 0;
  for (size_t k = 0; k < y.size(); ++k) {
    const double ek = r - yk;
    uk = uk + kp * ek + (ki * T - kp) * e_prev;
    worst = std::max({worst, std::abs(y[k] - yk), std::abs(u[k] - uk)});
    e_prev = ek;
    yk = a * yk + (1 - a) * uk;
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(y.back(), r, 1e-3);  // integral action
}

}  // namespace
}  // namespace blocksim
