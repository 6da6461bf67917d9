#include "tuning/physical_limit.hpp"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "robot/dynamics.hpp"

namespace blocksim::tuning {

namespace {

// The constraint map in sample space: x = S C q for q = (q_1..q_m), q_0 = 0, with x_0 = q_1 / (a dt^2 / 2)
// (one sample from rest) and x_j = (q_{j+1} - 2 q_j + q_{j-1}) / (a dt^2), so that the relaxation is |x|
// <= 1. Banded: the barrier method's Newton systems are pentadiagonal.
Eigen::SparseMatrix<double> scaled_second_difference(int m, double b0, double b) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(3 * m));
  t.emplace_back(0, 0, 1 / b0);
  for (int j = 1; j < m; ++j) {
    t.emplace_back(j, j, 1 / b);
    t.emplace_back(j, j - 1, -2 / b);
    if (j >= 2) t.emplace_back(j, j - 2, 1 / b);
  }
  Eigen::SparseMatrix<double> c(m, m);
  c.setFromTriplets(t.begin(), t.end());
  return c;
}

// The Fenchel dual of  min_q 1/2 ||r - q||^2  s.t. q = L w, |w_j| <= bound_j  at any y:
//   y.r - 1/2 ||y||^2 - sum_j bound_j |(L^T y)_j|  <=  the minimum.
// (For feasible w: 1/2 ||r - L w||^2 >= y.(r - L w) - 1/2 ||y||^2 >= y.r - 1/2 ||y||^2 - sum bound_j |(L^T
// y)_j|.) q_k = sum_{j <= k} (k - j + 1) w_j (0-based), so (L^T y)_j = sum_{k >= j} (k - j + 1) y_k: two
// reverse cumulative sums.
double dual_value(const Eigen::VectorXd& r, const Eigen::VectorXd& y, double b0, double b) {
  double value = y.dot(r) - 0.5 * y.squaredNorm();
  double s1 = 0, s2 = 0;
  for (Eigen::Index j = y.size() - 1; j >= 0; --j) {
    s1 += y(j);
    s2 += s1;
    value -= (j == 0 ? b0 : b) * std::abs(s2);
  }
  return value;
}

}  // namespace

DoubleIntegratorBound double_integrator_mse_bound(double step, double a_max, double t_end, double dt) {
  if (!(a_max > 0) || !(dt > 0) || !(t_end > dt)) throw std::invalid_argument("double_integrator_mse_bound");
  const int n = static_cast<int>(std::lround(t_end / dt));  // samples 1..n move; sample 0 is at rest
  const double b = a_max * dt * dt, b0 = 0.5 * b;
  // The first m samples only: dropping the later ones (their errors and constraints) can only lower the
  // minimum, so a bound of the window bounds the whole horizon. Four times the time-optimal move is long
  // enough that the best trajectory has arrived well inside it, so the window costs the bound nothing.
  const double t_move = 2 * std::sqrt(std::abs(step) / a_max);
  const int m = std::clamp(static_cast<int>(std::ceil(4 * t_move / dt)) + 10, 2, n);
  const Eigen::SparseMatrix<double> c = scaled_second_difference(m, b0, b);
  const Eigen::SparseMatrix<double> ct = c.transpose();
  const Eigen::VectorXd r = Eigen::VectorXd::Constant(m, step);
  Eigen::SparseMatrix<double> id(m, m);
  id.setIdentity();

  // Primal barrier method on q: minimise t/2 ||r - q||^2 - sum log(1 - x_j^2), x = C q; Newton steps.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m);
  auto f = [&](const Eigen::VectorXd& v) { return 0.5 * (r - v).squaredNorm(); };
  double t = 1.0 / std::max(1e-300, f(q));
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  bool analysed = false;
  DoubleIntegratorBound out;
  double best_lower = 0, best_primal = f(q);
  Eigen::VectorXd x(m), d1(m), d2(m);
  for (int outer = 0; outer < 60; ++outer) {
    for (int inner = 0; inner < 60; ++inner) {
      x = c * q;
      for (int j = 0; j < m; ++j) {
        const double d = 1 - x(j) * x(j);
        d1(j) = 2 * x(j) / d;                     // d/dx of -log(1 - x^2)
        d2(j) = 2 * (1 + x(j) * x(j)) / (d * d);  // and its second derivative
      }
      const Eigen::VectorXd grad = t * (q - r) + ct * d1;
      const Eigen::SparseMatrix<double> hess = t * id + ct * d2.asDiagonal() * c;
      if (!analysed) ldlt.analyzePattern(hess), analysed = true;
      ldlt.factorize(hess);
      const Eigen::VectorXd dq = -ldlt.solve(grad);
      const double decrement = -grad.dot(dq);
      ++out.iterations;
      if (decrement < 1e-9) break;
      // Stay strictly inside the box, then backtrack on the barrier objective.
      const Eigen::VectorXd dx = c * dq;
      double s = 1.0;
      for (int j = 0; j < m; ++j) {
        if (dx(j) > 0) s = std::min(s, 0.99 * (1 - x(j)) / dx(j));
        if (dx(j) < 0) s = std::min(s, 0.99 * (-1 - x(j)) / dx(j));
      }
      auto phi = [&](const Eigen::VectorXd& v) {
        const Eigen::VectorXd xv = c * v;
        double barrier = 0;
        for (int j = 0; j < m; ++j) barrier -= std::log(1 - xv(j) * xv(j));
        return t * f(v) + barrier;
      };
      const double phi0 = phi(q);
      while (s > 1e-12 && phi(q + s * dq) > phi0 - 0.25 * s * decrement) s *= 0.5;
      q += s * dq;
    }
    best_primal = std::min(best_primal, f(q));
    best_lower = std::max(best_lower, dual_value(r, r - q, b0, b));
    if (best_primal - best_lower <= 1e-7 * best_primal) break;
    t *= 20;
  }
  // Sample 0 (e = step) is in every trajectory's MSE; the samples beyond the window add >= 0 to the bound.
  const double samples = n + 1.0;
  out.lower = (step * step + 2 * best_lower) / samples;
  out.primal = (step * step + 2 * best_primal) / samples;
  return out;
}

double max_joint_acceleration(const robot::RobotModel& model, int joint, const MotionBox& box,
                              const robot::VectorJ& tau_max) {
  const int n = model.n;
  if (joint < 0 || joint >= n || box.q_lo.size() != n || box.q_hi.size() != n || box.qd_max.size() != n ||
      tau_max.size() != n || box.grid < 2)
    throw std::invalid_argument("max_joint_acceleration: sizes");
  robot::Workspace ws;
  const int g = box.grid;
  // Every point of a grid of g values per joint angle and g per rate (corners included): g^(2n) points.
  long total = 1;
  for (int i = 0; i < 2 * n; ++i) total *= g;
  double best = 0;
  robot::VectorJ q(n), qd(n);
  for (long idx = 0; idx < total; ++idx) {
    long rest = idx;
    for (int i = 0; i < 2 * n; ++i) {
      const double s = static_cast<double>(rest % g) / (g - 1);
      rest /= g;
      if (i < n)
        q(i) = box.q_lo(i) + s * (box.q_hi(i) - box.q_lo(i));
      else
        qd(i - n) = (2 * s - 1) * box.qd_max(i - n);
    }
    const robot::MatrixJ m_inv = robot::inertia(model, ws, q).inverse();
    const robot::VectorJ h = robot::nonlinear(model, ws, q, qd) + robot::friction(model, qd);
    const double drift = std::abs(m_inv.row(joint).dot(h));
    const double drive = m_inv.row(joint).cwiseAbs().dot(tau_max.cwiseAbs());
    best = std::max(best, drift + drive);
  }
  return best;
}

}  // namespace blocksim::tuning
