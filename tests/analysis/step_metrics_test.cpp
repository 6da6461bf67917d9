// Step metrics against closed forms: first- and second-order responses, ramps, hand-made sequences.
#include "analysis/step_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace blocksim::analysis {
namespace {

struct Series {
  std::vector<double> t, y;
};

// n + 1 samples y = f(t) on [t0, t0 + n dt], times as t0 + i dt (no accumulation drift).
Series sample(const std::function<double(double)>& f, double dt, int n, double t0 = 0) {
  Series s;
  for (int i = 0; i <= n; ++i) {
    s.t.push_back(t0 + i * dt);
    s.y.push_back(f(s.t.back()));
  }
  return s;
}

// Bisection on a continuous function known to change sign on [a, b].
double root(const std::function<double(double)>& g, double a, double b) {
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    ((g(a) < 0) == (g(m) < 0) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

TEST(StepMetrics, FirstOrderMatchesClosedForm) {
  const double tau = 0.5, dt = 1e-3, T = 5.0;
  const Series s = sample([&](double t) { return 1 - std::exp(-t / tau); }, dt, 5000);
  const StepMetrics m = step_metrics(s.t, s.y, 1.0);
  EXPECT_EQ(m.step_time, 0);
  EXPECT_EQ(m.initial_value, 0);
  EXPECT_EQ(m.final_reference, 1);
  EXPECT_EQ(m.overshoot_pct, 0);
  EXPECT_NEAR(m.rise_time, tau * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time, tau * std::log(50.0), 1e-6);
  EXPECT_NEAR(m.final_error, std::exp(-T / tau), 1e-15);
  // Integrals of e = exp(-t/τ); trapezoid error ~ dt²/12 ∫|e''| ≈ 1e-7 relative.
  EXPECT_NEAR(m.iae, tau * (1 - std::exp(-T / tau)), 1e-6);
  EXPECT_NEAR(m.ise, tau / 2 * (1 - std::exp(-2 * T / tau)), 1e-6);
  EXPECT_NEAR(m.itae, tau * tau * (1 - std::exp(-T / tau) * (1 + T / tau)), 1e-6);
  // MSE: geometric series Σ q^i / N with q = exp(-2 dt/τ), N = 5001 samples.
  const double q = std::exp(-2 * dt / tau);
  EXPECT_NEAR(m.mse, (1 - std::pow(q, 5001)) / (1 - q) / 5001, 1e-12);
  // Steady state: mean over t >= 4.5 s ≈ (1/0.5) ∫_{4.5}^{5} e^{-t/τ} dt.
  EXPECT_NEAR(m.steady_state_error, tau * (std::exp(-4.5 / tau) - std::exp(-T / tau)) / 0.5, 1e-6);
}

TEST(StepMetrics, BandOptionChangesSettlingTime) {
  const double tau = 0.2;
  const Series s = sample([&](double t) { return 1 - std::exp(-t / tau); }, 1e-3, 3000);
  StepOptions o;
  o.band = 0.05;
  EXPECT_NEAR(step_metrics(s.t, s.y, 1.0, o).settling_time, tau * std::log(20.0), 1e-6);
}

TEST(StepMetrics, SecondOrderUnderdampedOvershoot) {
  const double zeta = 0.3, wn = 2.0, wd = wn * std::sqrt(1 - zeta * zeta), phi = std::acos(zeta);
  auto y = [&](double t) {
    return 1 - std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + phi);
  };
  const Series s = sample(y, 1e-3, 20000);
  const StepMetrics m = step_metrics(s.t, s.y, 1.0);
  const double mp = 100 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(m.overshoot_pct, mp, 1e-4);

  // Rise: first crossings of 0.1 and 0.9 before the first peak at π/ωd.
  const double tp = std::numbers::pi / wd;
  const double t10 = root([&](double t) { return y(t) - 0.1; }, 0, tp);
  const double t90 = root([&](double t) { return y(t) - 0.9; }, 0, tp);
  EXPECT_NEAR(m.rise_time, t90 - t10, 1e-6);
  // Settling: the last time |y − 1| = 0.02. The envelope e^{−ζωn t}/√(1−ζ²) bounds it from above; scan the
  // analytic response backwards from there for the last band exit and refine it by bisection.
  const double t_env = std::log(1 / (0.02 * std::sqrt(1 - zeta * zeta))) / (zeta * wn);
  auto g = [&](double t) { return std::abs(y(t) - 1) - 0.02; };
  double b = t_env;
  while (g(b - 1e-4) <= 0) b -= 1e-4;
  const double ts = root(g, b - 1e-4, b);
  EXPECT_LT(ts, t_env);
  EXPECT_NEAR(m.settling_time, ts, 1e-6);
}

TEST(StepMetrics, NeverRises) {
  // Goes only half way: passes 10 % but never 90 %, never within 2 % of the reference.
  const Series s = sample([](double t) { return 0.5 * (1 - std::exp(-t)); }, 1e-2, 1000);
  const StepMetrics m = step_metrics(s.t, s.y, 1.0);
  EXPECT_TRUE(std::isnan(m.rise_time));
  EXPECT_TRUE(std::isnan(m.settling_time));
  EXPECT_EQ(m.overshoot_pct, 0);
  EXPECT_NEAR(m.final_error, 0.5 + 0.5 * std::exp(-10.0), 1e-12);
}

TEST(StepMetrics, NeverSettles) {
  // Undamped: y = 1 − cos(ωt), ends at a peak (t_end = 5 periods + half), 100 % overshoot.
  const double w = 2 * std::numbers::pi;
  const Series s = sample([&](double t) { return 1 - std::cos(w * t); }, 1e-3, 5500);
  const StepMetrics m = step_metrics(s.t, s.y, 1.0);
  EXPECT_TRUE(std::isnan(m.settling_time));
  EXPECT_NEAR(m.overshoot_pct, 100, 1e-9);
  // Linear interpolation between samples errs by about dt²/8·|y''|/|y'| ≈ 2e-6 s at the 10 % crossing here.
  EXPECT_NEAR(m.rise_time, (std::acos(0.1) - std::acos(0.9)) / w, 5e-6);
}

TEST(StepMetrics, NegativeStep) {
  // From +1 down to −1 with τ = 0.4: the same times as the positive step.
  const double tau = 0.4;
  const Series s = sample([&](double t) { return 1 - 2 * (1 - std::exp(-t / tau)); }, 1e-3, 4000);
  const StepMetrics m = step_metrics(s.t, s.y, -1.0);
  EXPECT_EQ(m.initial_value, 1);
  EXPECT_EQ(m.overshoot_pct, 0);
  EXPECT_NEAR(m.rise_time, tau * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time, tau * std::log(50.0), 1e-6);
}

TEST(StepMetrics, NegativeStepOvershootIsInItsDirection) {
  const double zeta = 0.5, wn = 3.0, wd = wn * std::sqrt(1 - zeta * zeta), phi = std::acos(zeta);
  auto unit = [&](double t) {
    return 1 - std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + phi);
  };
  const Series s = sample([&](double t) { return 2 - 3 * unit(t); }, 1e-3, 10000);  // 2 -> −1
  const StepMetrics m = step_metrics(s.t, s.y, -1.0);
  EXPECT_NEAR(m.overshoot_pct, 100 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta)), 1e-4);
}

TEST(StepMetrics, RampResponseIsExactUnderLinearInterpolation) {
  // y rises linearly to 1 over T = 2 s, then holds: rise = 0.8 T, settling = 0.98 T.
  const double T = 2.0;
  const Series s = sample([&](double t) { return std::min(t / T, 1.0); }, 0.01, 400);
  const StepMetrics m = step_metrics(s.t, s.y, 1.0);
  EXPECT_NEAR(m.rise_time, 0.8 * T, 1e-12);
  EXPECT_NEAR(m.settling_time, 0.98 * T, 1e-12);
  EXPECT_EQ(m.overshoot_pct, 0);
  EXPECT_NEAR(m.iae, T / 2, 1e-12);                          // piecewise linear: trapezoid is exact
  EXPECT_NEAR(m.ise, T / 3, 0.01 * 0.01 / (6 * T) + 1e-12);  // trapezoid error of a parabola: dt²/(6T)
  EXPECT_NEAR(m.itae, T * T / 6, 1e-4);
  EXPECT_EQ(m.final_error, 0);
}

TEST(StepMetrics, RampReferenceWithConstantLag) {
  // r = t, y = t − 0.5: e = 0.5 everywhere.
  Series s = sample([](double t) { return t - 0.5; }, 0.1, 30);
  std::vector<double> r = s.t;
  const StepMetrics m = step_metrics(s.t, s.y, r);
  EXPECT_NEAR(m.mse, 0.25, 1e-12);
  EXPECT_NEAR(m.iae, 0.5 * 3.0, 1e-12);
  EXPECT_NEAR(m.ise, 0.25 * 3.0, 1e-12);
  EXPECT_NEAR(m.final_error, 0.5, 1e-12);
  EXPECT_NEAR(m.steady_state_error, 0.5, 1e-12);
  EXPECT_NEAR(m.step_time, 0.1, 1e-12);  // the reference first changes at the second sample
}

TEST(StepMetrics, ReferenceSteppingLaterMeasuresFromTheStep) {
  const double tau = 0.3, ts = 1.0, T = 4.0;
  const Series s = sample([&](double t) { return t < ts ? 0.0 : 1 - std::exp(-(t - ts) / tau); }, 1e-3, 4000);
  std::vector<double> r;
  for (double t : s.t) r.push_back(t < ts ? 0.0 : 1.0);
  const StepMetrics m = step_metrics(s.t, s.y, r);
  EXPECT_NEAR(m.step_time, ts, 1e-12);
  EXPECT_NEAR(m.rise_time, tau * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time, tau * std::log(50.0), 1e-6);
  const double d = T - ts;
  EXPECT_NEAR(m.itae, tau * tau * (1 - std::exp(-d / tau) * (1 + d / tau)), 1e-6);
  // The trapezoid over the samples spreads the error's jump at t = 1 over the sample interval before it:
  // + dt/2 · |e(1)| = 0.5e-3.
  EXPECT_NEAR(m.iae, tau * (1 - std::exp(-d / tau)) + 0.5e-3, 1e-6);
}

TEST(StepMetrics, InitialValueIsTheSampleBeforeTheStep) {
  // y drifts from 0.2 to 0.3 before the reference steps (0.2 -> 1.2) at t = 1, then closes the remaining 0.9
  // with a first-order lag. Measured from y(1⁻) ≈ 0.3 the step is 0.9 and the 2 % settling time is τ ln 50;
  // measured from y(t0) = 0.2 it would be τ ln 45.
  const double tau = 0.25;
  const Series s =
      sample([&](double t) { return t < 1 ? 0.2 + 0.1 * t : 0.3 + 0.9 * (1 - std::exp(-(t - 1) / tau)); },
             1e-3, 4000);
  std::vector<double> r;
  for (double t : s.t) r.push_back(t < 1 ? 0.2 : 1.2);
  const StepMetrics m = step_metrics(s.t, s.y, r);
  EXPECT_NEAR(m.initial_value, 0.2 + 0.1 * 0.999, 1e-12);
  EXPECT_NEAR(m.settling_time, tau * std::log(50.0), 1e-4);
}

TEST(StepMetrics, HandMadeSequence) {
  const std::vector<double> t{0, 1, 2, 3}, y{0, 1, 2, 3};
  const StepMetrics m = step_metrics(t, y, 1.0);
  // e = r − y = {1, 0, −1, −2}
  EXPECT_DOUBLE_EQ(m.mse, (1 + 0 + 1 + 4) / 4.0);
  EXPECT_DOUBLE_EQ(m.iae, 0.5 + 0.5 + 1.5);
  EXPECT_DOUBLE_EQ(m.ise, 0.5 + 0.5 + 2.5);
  EXPECT_DOUBLE_EQ(m.itae, 0 + 1 + 4);  // t|e| = {0, 0, 2, 6}
  EXPECT_DOUBLE_EQ(m.final_error, 2);
  EXPECT_DOUBLE_EQ(m.steady_state_error, 2);  // only t = 3 lies in the last 10 % (t >= 2.7)
  EXPECT_DOUBLE_EQ(m.overshoot_pct, 200);
  EXPECT_DOUBLE_EQ(m.rise_time, 0.8);  // 0.1 at t = 0.1, 0.9 at t = 0.9
  EXPECT_TRUE(std::isnan(m.settling_time));
  EXPECT_DOUBLE_EQ(mean_square_error(y, std::vector<double>(4, 1.0)), 1.5);
}

TEST(StepMetrics, ZeroStepHasNoStepFigures) {
  const std::vector<double> t{0, 1, 2}, y{1, 1, 1};
  const StepMetrics m = step_metrics(t, y, 1.0);
  EXPECT_TRUE(std::isnan(m.overshoot_pct));
  EXPECT_TRUE(std::isnan(m.rise_time));
  EXPECT_TRUE(std::isnan(m.settling_time));
  EXPECT_EQ(m.mse, 0);
  EXPECT_EQ(m.iae, 0);
}

TEST(StepMetrics, SettledFromTheFirstSampleAfterTheStep) {
  // The reference steps at t = 1 and y jumps there exactly: settled immediately, rise time 0.
  const std::vector<double> t{0, 1, 2, 3}, y{0, 1, 1, 1}, r{0, 1, 1, 1};
  const StepMetrics m = step_metrics(t, y, r);
  EXPECT_EQ(m.settling_time, 0);
  EXPECT_EQ(m.rise_time, 0);
  EXPECT_EQ(m.step_time, 1);
}

TEST(StepMetrics, RejectsBadInput) {
  const std::vector<double> t{0, 1, 2}, y{0, 1}, one{0};
  EXPECT_THROW(step_metrics(t, y, 1.0), std::invalid_argument);
  EXPECT_THROW(step_metrics(one, one, 1.0), std::invalid_argument);
  const std::vector<double> y3{0, 1, 1}, r2{1, 1};
  EXPECT_THROW(step_metrics(t, y3, r2), std::invalid_argument);
  StepOptions o;
  o.band = 1.5;
  EXPECT_THROW(step_metrics(t, y3, 1.0, o), std::invalid_argument);
  const std::vector<double> backwards{0, 2, 1};
  EXPECT_THROW(step_metrics(backwards, y3, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace blocksim::analysis
