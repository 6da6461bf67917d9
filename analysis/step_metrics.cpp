#include "analysis/step_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace blocksim::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Either a column or a constant, read the same way so one implementation serves both overloads.
struct RefView {
  std::span<const double> values;
  double constant = 0;
  double operator[](size_t i) const { return values.empty() ? constant : values[i]; }
};

void check_inputs(std::span<const double> t, std::span<const double> y, const StepOptions& o) {
  if (t.size() != y.size()) throw std::invalid_argument("step_metrics: t and y differ in length");
  if (t.size() < 2) throw std::invalid_argument("step_metrics: needs at least 2 samples");
  if (!(o.band > 0 && o.band < 1)) throw std::invalid_argument("step_metrics: band must be in (0, 1)");
  if (!(o.rise_low >= 0 && o.rise_low < o.rise_high && o.rise_high <= 1))
    throw std::invalid_argument("step_metrics: rise limits must satisfy 0 <= low < high <= 1");
  if (!(o.steady_state_window > 0 && o.steady_state_window <= 1))
    throw std::invalid_argument("step_metrics: steady_state_window must be in (0, 1]");
}

// Time at which the normalised response z = (y − y0)/step first reaches `level`, searching from sample k;
// linear between samples. NaN if it never does.
double first_crossing(std::span<const double> t, std::span<const double> y, size_t k, double y0, double step,
                      double level) {
  double z_prev = 0;
  for (size_t i = k; i < y.size(); ++i) {
    const double z = (y[i] - y0) / step;
    if (z >= level) {
      if (i == k) return t[k];
      return t[i - 1] + (level - z_prev) / (z - z_prev) * (t[i] - t[i - 1]);
    }
    z_prev = z;
  }
  return kNaN;
}

StepMetrics compute(std::span<const double> t, std::span<const double> y, RefView r, const StepOptions& o) {
  const size_t n = t.size();
  for (size_t i = 1; i < n; ++i)
    if (t[i] < t[i - 1]) throw std::invalid_argument("step_metrics: time decreases");

  StepMetrics m;
  size_t k = 0;  // first sample of the step
  for (size_t i = 1; i < n && k == 0; ++i)
    if (r[i] != r[0]) k = i;
  m.step_time = t[k];
  m.initial_value = y[k == 0 ? 0 : k - 1];
  m.final_reference = r[n - 1];

  const double step = m.final_reference - m.initial_value;
  const double scale = std::max(std::abs(m.final_reference), std::abs(m.initial_value));
  if (step == 0 || std::abs(step) <= 4 * std::numeric_limits<double>::epsilon() * scale) {
    m.overshoot_pct = m.rise_time = m.settling_time = kNaN;
  } else {
    double z_max = -std::numeric_limits<double>::infinity();
    for (size_t i = k; i < n; ++i) z_max = std::max(z_max, (y[i] - m.initial_value) / step);
    m.overshoot_pct = std::max(0.0, z_max - 1) * 100;

    const double t_low = first_crossing(t, y, k, m.initial_value, step, o.rise_low);
    const double t_high = first_crossing(t, y, k, m.initial_value, step, o.rise_high);
    m.rise_time = t_high - t_low;  // NaN propagates from "never reached"

    // Distance from the final reference in units of the step; settled once it stays <= band.
    auto dist = [&](size_t i) { return std::abs((y[i] - m.final_reference) / step); };
    size_t last_out = n;  // n: never outside after the step
    for (size_t i = n; i-- > k;) {
      if (dist(i) > o.band) {
        last_out = i;
        break;
      }
    }
    if (last_out == n) {
      m.settling_time = 0;
    } else if (last_out == n - 1) {
      m.settling_time = kNaN;
    } else {
      const size_t i = last_out;
      const double d0 = dist(i), d1 = dist(i + 1);
      const double t_in = t[i] + (d0 - o.band) / (d0 - d1) * (t[i + 1] - t[i]);
      m.settling_time = t_in - m.step_time;
    }
  }

  // Error integrals: trapezoidal over the samples.
  const double t0 = t[0], t_end = t[n - 1];
  const double t_window = t_end - o.steady_state_window * (t_end - t0);
  double sum_sq = 0, ss_sum = 0;
  size_t ss_count = 0;
  double prev_abs = 0, prev_sq = 0, prev_w = 0;
  for (size_t i = 0; i < n; ++i) {
    const double e = r[i] - y[i];
    const double ae = std::abs(e), se = e * e;
    const double w = std::max(0.0, t[i] - m.step_time) * ae;
    sum_sq += se;
    if (t[i] >= t_window) ss_sum += ae, ++ss_count;
    if (i > 0) {
      const double dt = t[i] - t[i - 1];
      m.iae += 0.5 * (ae + prev_abs) * dt;
      m.ise += 0.5 * (se + prev_sq) * dt;
      m.itae += 0.5 * (w + prev_w) * dt;
    }
    prev_abs = ae, prev_sq = se, prev_w = w;
  }
  m.mse = sum_sq / static_cast<double>(n);
  m.steady_state_error = ss_sum / static_cast<double>(ss_count);  // the last sample is always in the window
  m.final_error = std::abs(r[n - 1] - y[n - 1]);
  return m;
}

}  // namespace

StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, std::span<const double> ref,
                         const StepOptions& options) {
  check_inputs(t, y, options);
  if (ref.size() != t.size()) throw std::invalid_argument("step_metrics: t and ref differ in length");
  return compute(t, y, RefView{ref, 0}, options);
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, double ref,
                         const StepOptions& options) {
  check_inputs(t, y, options);
  return compute(t, y, RefView{{}, ref}, options);
}

double mean_square_error(std::span<const double> y, std::span<const double> ref) {
  if (y.size() != ref.size()) throw std::invalid_argument("mean_square_error: y and ref differ in length");
  if (y.empty()) throw std::invalid_argument("mean_square_error: no samples");
  double s = 0;
  for (size_t i = 0; i < y.size(); ++i) s += (ref[i] - y[i]) * (ref[i] - y[i]);
  return s / static_cast<double>(y.size());
}

}  // namespace blocksim::analysis
