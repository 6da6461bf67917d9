#include "design/frequency.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>

namespace blocksim::design {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bisection in log w of a sign change of g between a and b.
template <class F>
double locate(const F& g, double a, double b) {
  double ga = g(a);
  for (int i = 0; i < 200 && b - a > 1e-15 * b; ++i) {
    const double mid = std::sqrt(a * b);
    const double gm = g(mid);
    if ((gm > 0) == (ga > 0)) a = mid, ga = gm;
    else b = mid;
  }
  return std::sqrt(a * b);
}

}  // namespace

std::complex<double> response(const LinearModel& m, double w, int out, int in) {
  using C = std::complex<double>;
  const C s = m.sample_time > 0 ? std::exp(C(0, w * m.sample_time)) : C(0, w);
  std::complex<double> g = m.D(out, in);
  if (m.A.rows() == 0) return g;
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(m.A.rows(), m.A.cols()) - m.A.cast<C>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(m.B.col(in).cast<C>());
  return g + (m.C.row(out).cast<C>() * x)(0);
}

BodeData bode(const LinearModel& m, double w_min, double w_max, int points, int out, int in) {
  BodeData b;
  double last = 0;
  for (int k = 0; k < points; ++k) {
    const double w = points == 1 ? w_min : w_min * std::pow(w_max / w_min, static_cast<double>(k) / (points - 1));
    const std::complex<double> g = response(m, w, out, in);
    double ph = std::arg(g) * 180 / std::numbers::pi;
    if (k > 0) ph -= 360 * std::round((ph - last) / 360);
    last = ph;
    b.w.push_back(w);
    b.magnitude_db.push_back(20 * std::log10(std::abs(g)));
    b.phase_deg.push_back(ph);
  }
  return b;
}

void default_range(const LinearModel& m, double& w_min, double& w_max) {
  double lo = kInf, hi = 0;
  const auto take = [&](std::complex<double> p) {
    double r = std::abs(p);
    if (m.sample_time > 0) r = std::abs(std::log(p)) / m.sample_time;  // z = e^{sT}
    if (r > 1e-12 && std::isfinite(r)) lo = std::min(lo, r), hi = std::max(hi, r);
  };
  for (auto p : poles(m)) take(p);
  if (m.inputs.size() == 1 && m.outputs.size() == 1)
    for (auto z : zeros(m)) take(z);
  if (hi == 0) lo = hi = 1;
  w_min = lo * 1e-3, w_max = hi * 1e3;
  // A sampled model's band ends at the Nyquist frequency, where its phase crossover often lies (z = -1).
  if (m.sample_time > 0) w_max = std::numbers::pi / m.sample_time * (1 - 1e-9);
  if (w_min >= w_max) w_min = w_max * 1e-6;
}

Margins margins(const LinearModel& m, double w_min, double w_max) {
  Margins r{kInf, kInf, kNaN, kInf, kNaN, kInf, kInf, kNaN};
  const auto phase_crossover = [&](double w, double gm) {
    const double db = 20 * std::log10(gm);
    if (!std::isfinite(r.gain_margin_db) || std::abs(db) < std::abs(r.gain_margin_db))
      r.gain_margin = gm, r.gain_margin_db = db, r.phase_crossover = w;
    if (db > 0 && db < r.upper_gain_margin_db) r.upper_gain_margin_db = db, r.upper_phase_crossover = w;
  };
  const int n = 4000;
  const auto wk = [&](int k) { return w_min * std::pow(w_max / w_min, static_cast<double>(k) / (n - 1)); };
  const auto gain = [&](double w) { return std::abs(response(m, w)) - 1; };
  const auto imag = [&](double w) { return response(m, w).imag(); };
  double g0 = gain(wk(0)), i0 = imag(wk(0));
  for (int k = 1; k < n; ++k) {
    const double a = wk(k - 1), b = wk(k), g1 = gain(b), i1 = imag(b);
    if ((g0 > 0) != (g1 > 0)) {
      const double w = locate(gain, a, b);
      double pm = 180 + std::arg(response(m, w)) * 180 / std::numbers::pi;
      if (pm > 180) pm -= 360;
      if (!std::isfinite(r.phase_margin) || std::abs(pm) < std::abs(r.phase_margin)) {
        r.phase_margin = pm, r.gain_crossover = w;
        r.delay_margin = pm > 0 ? pm * std::numbers::pi / 180 / w : 0;
      }
    }
    if ((i0 > 0) != (i1 > 0)) {
      const double w = locate(imag, a, b);
      const std::complex<double> l = response(m, w);
      if (l.real() < 0) phase_crossover(w, 1 / std::abs(l));
    }
    g0 = g1, i0 = i1;
  }
  // A sampled loop's response is real at the Nyquist frequency (z = -1), the end of its range: the phase
  // touches -180 deg there without a sign change of Im L to find.
  if (m.sample_time > 0 && w_max >= std::numbers::pi / m.sample_time * (1 - 1e-6)) {
    const double w = std::numbers::pi / m.sample_time;
    const std::complex<double> l = response(m, w);
    if (l.real() < 0 && std::abs(l.imag()) <= 1e-9 * std::abs(l)) phase_crossover(w, 1 / std::abs(l));
  }
  return r;
}

std::vector<std::complex<double>> poles(const LinearModel& m) {
  std::vector<std::complex<double>> p;
  if (m.A.rows() == 0) return p;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(m.A, false);
  for (long i = 0; i < es.eigenvalues().size(); ++i) p.push_back(es.eigenvalues()[i]);
  return p;
}

std::vector<std::complex<double>> zeros(const LinearModel& m) {
  std::vector<std::complex<double>> z;
  const long nx = m.A.rows();
  if (nx == 0 || m.B.cols() != 1 || m.C.rows() != 1) return z;
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(nx + 1, nx + 1), Q = Eigen::MatrixXd::Zero(nx + 1, nx + 1);
  P.topLeftCorner(nx, nx) = m.A, P.topRightCorner(nx, 1) = m.B, P.bottomLeftCorner(1, nx) = m.C;
  P(nx, nx) = m.D(0, 0);
  Q.topLeftCorner(nx, nx).setIdentity();
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(P, Q, false);
  const auto& alpha = ges.alphas();
  const auto& beta = ges.betas();
  const double scale = std::max(1.0, P.norm());
  for (long i = 0; i < alpha.size(); ++i) {
    if (std::abs(beta[i]) > 1e-10 * std::abs(alpha[i]) && std::abs(beta[i]) > 1e-14 * scale) z.push_back(alpha[i] / beta[i]);
  }
  return z;
}

}  // namespace blocksim::design
