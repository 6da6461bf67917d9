#include "analysis/torque_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace blocksim::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Linear interpolation of (t, x) at n uniform times from t0 to t_end, into out (already sized n).
void resample_uniform(std::span<const double> t, std::span<const double> x, std::span<double> out) {
  const size_t n = out.size();
  const double t0 = t.front(), dt = (t.back() - t0) / static_cast<double>(n - 1);
  size_t i = 0;
  for (size_t j = 0; j < n; ++j) {
    const double tj = j + 1 == n ? t.back() : t0 + static_cast<double>(j) * dt;
    while (i + 2 < t.size() && t[i + 1] <= tj) ++i;
    const double span = t[i + 1] - t[i];
    const double a = span > 0 ? std::clamp((tj - t[i]) / span, 0.0, 1.0) : 1.0;
    out[j] = x[i] + a * (x[i + 1] - x[i]);
  }
}
}  // namespace

double hf_power_share(std::span<const double> x, double sample_rate_hz, double cutoff_hz,
                      TorqueWorkspace& work) {
  const size_t n = x.size();
  if (n < 2) throw std::invalid_argument("hf_power_share: needs at least 2 samples");
  if (!(cutoff_hz > 0)) throw std::invalid_argument("hf_power_share: cutoff must be > 0");
  if (cutoff_hz >= sample_rate_hz / 2) return 0;

  // Least-squares line a + b (j − j̄) over the sample index.
  const double jm = 0.5 * static_cast<double>(n - 1);
  double mean = 0, energy = 0;
  for (double v : x) mean += v, energy += v * v;
  mean /= static_cast<double>(n);
  double sjx = 0, sjj = 0;
  for (size_t j = 0; j < n; ++j) {
    const double dj = static_cast<double>(j) - jm;
    sjx += dj * (x[j] - mean);
    sjj += dj * dj;
  }
  const double slope = sjx / sjj;

  const size_t m = next_pow2(n);
  work.plan.reset(m);
  work.padded.assign(m, 0.0);
  double residual = 0;
  for (size_t j = 0; j < n; ++j) {
    const double v = x[j] - mean - slope * (static_cast<double>(j) - jm);
    work.padded[j] = v;
    residual += v * v;
  }
  // What is left of a straight line is rounding noise, whose spectrum means nothing.
  if (residual <= 1e-20 * energy || residual == 0) return 0;

  work.spectrum.resize(m / 2 + 1);
  work.plan.forward(work.padded, work.spectrum);
  // The bins k and m - k of a real signal have the same power: each bin strictly between 0 and m/2 counts
  // twice, for itself and its mirror, at the frequency k fs / m of both.
  double total = 0, high = 0;
  for (size_t k = 0; k <= m / 2; ++k) {
    const double p = (k == 0 || 2 * k == m ? 1.0 : 2.0) * std::norm(work.spectrum[k]);
    const double f = static_cast<double>(k) * sample_rate_hz / static_cast<double>(m);
    total += p;
    if (f > cutoff_hz) high += p;
  }
  return high / total;
}

TorqueMetrics torque_metrics(std::span<const double> t, std::span<const double> tau,
                             const TorqueOptions& options, TorqueWorkspace& work) {
  const size_t n = t.size();
  if (tau.size() != n) throw std::invalid_argument("torque_metrics: t and tau differ in length");
  if (n < 2) throw std::invalid_argument("torque_metrics: needs at least 2 samples");
  if (!(options.cutoff_hz > 0)) throw std::invalid_argument("torque_metrics: cutoff must be > 0");

  TorqueMetrics m;
  for (size_t i = 0; i < n; ++i) {
    if (i > 0 && t[i] < t[i - 1]) throw std::invalid_argument("torque_metrics: time decreases");
    m.peak_abs = std::max(m.peak_abs, std::abs(tau[i]));
    if (i > 0) m.total_variation += std::abs(tau[i] - tau[i - 1]);
  }
  const double duration = t[n - 1] - t[0];
  if (!(duration > 0)) {
    m.total_variation_per_s = m.hf_power_share = m.sample_rate_hz = kNaN;
    return m;
  }
  m.total_variation_per_s = m.total_variation / duration;

  const double dt = duration / static_cast<double>(n - 1);
  m.sample_rate_hz = 1 / dt;
  bool uniform = true;
  for (size_t i = 1; i < n && uniform; ++i) uniform = std::abs((t[i] - t[i - 1]) - dt) <= 1e-6 * dt;
  std::span<const double> x = tau;
  if (!uniform) {
    work.samples.resize(n);
    resample_uniform(t, tau, work.samples);
    x = work.samples;
  }
  m.hf_power_share = hf_power_share(x, m.sample_rate_hz, options.cutoff_hz, work);
  return m;
}

TorqueMetrics torque_metrics(std::span<const double> t, std::span<const double> tau,
                             const TorqueOptions& options) {
  TorqueWorkspace work;
  return torque_metrics(t, tau, options, work);
}

}  // namespace blocksim::analysis
