#include "design/sampling.hpp"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::design {

void zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T, Eigen::MatrixXd& Phi, Eigen::MatrixXd& Gamma) {
  const long n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * T;
  M.topRightCorner(n, m) = B * T;
  const Eigen::MatrixXd E = M.exp();
  Phi = E.topLeftCorner(n, n);
  Gamma = E.topRightCorner(n, m);
}

LinearModel to_discrete(const LinearModel& m, double T) {
  LinearModel d = m;
  zero_order_hold(m.A, m.B, T, d.A, d.B);
  d.sample_time = T;
  return d;
}

LinearModel to_continuous(const LinearModel& m) {
  const double T = m.sample_time;
  const long n = m.A.rows(), k = m.B.cols();
  LinearModel c = m;
  c.sample_time = 0;
  c.method_note += "; the continuous equivalent of the model sampled at T = " + format_number(T) +
                   " s (the inverse of its zero-order hold, by the matrix logarithm)";
  if (n == 0) return c;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(m.A, false);
  for (long i = 0; i < n; ++i) {
    const std::complex<double> z = es.eigenvalues()[i];
    if (std::abs(z.imag()) <= 1e-12 * std::max(1.0, std::abs(z)) && z.real() <= 1e-12) {
      throw InputError({"<command line>", 0, 0},
                       "--continuous: the sampled model has a pole at z = " + format_number(z.real()) +
                           (std::abs(z.real()) <= 1e-12 ? " (a pure delay)" : "") +
                           ", on the negative real axis, where no continuous system sampled by a zero-order hold has one; "
                           "leave --continuous out and use the sampled model");
    }
  }
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(n + k, n + k);
  E.topLeftCorner(n, n) = m.A;
  E.topRightCorner(n, k) = m.B;
  const Eigen::MatrixXd L = E.log() / T;
  c.A = L.topLeftCorner(n, n);
  c.B = L.topRightCorner(n, k);
  return c;
}

}  // namespace blocksim::design
