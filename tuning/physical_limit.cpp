#include "tuning/physical_limit.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "robot/dynamics.hpp"

namespace blocksim::tune {

namespace {

// w = C q for q = (q_1..q_N), q_0 = 0: w_0 = q_1 (bounded by a dt^2 / 2, the reach of one sample from rest),
// w_j = q_{j+1} - 2 q_j + q_{j-1} (bounded by a dt^2). Rows are scaled by 1/bound so that the box is [-1, 1].
Eigen::SparseMatrix<double> scaled_second_difference(int n, double b0, double b) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(3 * n));
  t.emplace_back(0, 0, 1 / b0);
  for (int j = 1; j < n; ++j) {
    t.emplace_back(j, j, 1 / b);
    t.emplace_back(j, j - 1, -2 / b);
    if (j >= 2) t.emplace_back(j, j - 2, 1 / b);
  }
  Eigen::SparseMatrix<double> c(n, n);
  c.setFromTriplets(t.begin(), t.end());
  return c;
}

// The Fenchel dual value at y (one entry per sample k = 1..N) of
//   min_w 1/2 ||r - L w||^2 + 1/2 step^2 (the k = 0 sample)  s.t. |w_j| <= bound_j,   L = C^-1:
//   g(y) = y.r - 1/2 ||y||^2 - sum_j bound_j |(L^T y)_j| + 1/2 step^2 <= the primal minimum, for every y.
// (L^T y)_j = sum_{k >= j} (k - j + 1) y_k over 1-based samples k, with w_0 reaching q_k as k q_1: two
// reverse cumulative sums.
double dual_value(const Eigen::VectorXd& y, double step, double b0, double b) {
  const Eigen::Index n = y.size();
  double value = 0.5 * step * step;
  for (Eigen::Index k = 0; k < n; ++k) value += y(k) * step - 0.5 * y(k) * y(k);
  // s1_j = sum_{k >= j} y_k, s2_j = sum_{k >= j} s1_k = sum_{k >= j} (k - j + 1) y_k (0-based k, j).
  double s1 = 0, s2 = 0;
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    s1 += y(j);
    s2 += s1;
    // w_j (0-based) enters q_k for k >= j with weight (k - j + 1); w_0 = q_1 enters q_k with weight k + 1 -
    // 0.
    value -= (j == 0 ? b0 : b) * std::abs(s2);
  }
  return value;
}

}  // namespace

DoubleIntegratorBound double_integrator_mse_bound(double step, double a_max, double t_end, double dt) {
  if (!(a_max > 0) || !(dt > 0) || !(t_end > dt)) throw std::invalid_argument("double_integrator_mse_bound");
  const int n = static_cast<int>(std::lround(t_end / dt));  // samples 1..n move; sample 0 is at rest
  const double b = a_max * dt * dt, b0 = 0.5 * b;
  const Eigen::SparseMatrix<double> c = scaled_second_difference(n, b0, b);
  const Eigen::SparseMatrix<double> ctc = Eigen::SparseMatrix<double>(c.transpose()) * c;
  const Eigen::VectorXd r = Eigen::VectorXd::Constant(n, step);

  // ADMM on min 1/2 ||r - q||^2 s.t. z = C q in [-1, 1]; the q-update is one banded solve.
  double rho = 1.0 / ctc.diagonal().mean();
  Eigen::SparseMatrix<double> id(n, n);
  id.setIdentity();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(id + rho * ctc);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), z = Eigen::VectorXd::Zero(n), u = Eigen::VectorXd::Zero(n);
  DoubleIntegratorBound out;
  double best_lower = -1, best_primal = 1e300;
  const int max_iter = 20000;
  for (int it = 1; it <= max_iter; ++it) {
    q = solver.solve(r + rho * (c.transpose() * (z - u)));
    const Eigen::VectorXd cq = c * q;
    const Eigen::VectorXd z_old = z;
    z = (cq + u).cwiseMax(-1.0).cwiseMin(1.0);
    u += cq - z;
    // Residual balancing keeps ADMM fast across the orders of magnitude between a_max dt^2 and the step.
    const double primal_res = (cq - z).norm(), dual_res = rho * (c.transpose() * (z - z_old)).norm();
    bool refactor = false;
    if (primal_res > 10 * dual_res)
      rho *= 2, u /= 2, refactor = true;
    else if (dual_res > 10 * primal_res)
      rho /= 2, u *= 2, refactor = true;
    if (refactor) solver.compute(id + rho * ctc);
    if (it % 50 == 0 || it == max_iter) {
      // A feasible trajectory from z (the box-projected second differences), and the dual at its residual.
      Eigen::VectorXd qf(n);
      double prev = 0, cur = 0;
      for (int k = 0; k < n; ++k) {
        const double w = z(k) * (k == 0 ? b0 : b);
        const double next = k == 0 ? w : 2 * cur - prev + w;
        prev = cur, cur = next;
        qf(k) = next;
      }
      const double primal = 0.5 * step * step + 0.5 * (r - qf).squaredNorm();
      const double lower = dual_value(r - qf, step, b0, b);
      best_primal = std::min(best_primal, primal);
      best_lower = std::max(best_lower, lower);
      out.iterations = it;
      if (best_primal - best_lower <= 1e-6 * best_primal) break;
    }
  }
  const double samples = n + 1.0;
  out.lower = 2 * std::max(best_lower, 0.0) / samples;
  out.primal = 2 * best_primal / samples;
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

}  // namespace blocksim::tune
