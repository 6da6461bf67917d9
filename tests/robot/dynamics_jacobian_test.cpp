// The exact Jacobians of the dynamics (dual numbers through the generic kernels) against central
// differences of the double kernels and against M^-1 / M computed on their own.
#include <gtest/gtest.h>

#include <functional>

#include "robot/dynamics_jacobian.hpp"
#include "tests/robot/robot_test_helpers.hpp"

namespace blocksim::robot {
namespace {

using testing::random_q;

std::vector<const RobotModel*> models() {
  return testing::dynamics_models();
}

// Joint speeds of magnitude 0.2 .. 2 with random signs: the difference steps below never cross qd = 0, where
// Coulomb friction steps.
VectorJ speeds(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> mag(0.2, 2.0);
  std::bernoulli_distribution negative(0.5);
  VectorJ v(n);
  for (int i = 0; i < n; ++i) v[i] = negative(rng) ? -mag(rng) : mag(rng);
  return v;
}

// d f / d x by central differences, step h per coordinate. Their error is rounding, about eps |f| / h =
// 2e-10 |f| at h = 1e-6, plus truncation h^2 |f'''| / 6, about 2e-13 |f'''|: the tests allow 1e-8 of the
// largest entry of the Jacobian or of f, fifty times the rounding (they pass at 1e-9).
MatrixJ central(const std::function<VectorJ(const VectorJ&)>& f, const VectorJ& x, double h = 1e-6) {
  const int n = static_cast<int>(x.size());
  MatrixJ J(n, n);
  VectorJ xp = x;
  for (int j = 0; j < n; ++j) {
    xp[j] = x[j] + h;
    const VectorJ fp = f(xp);
    xp[j] = x[j] - h;
    const VectorJ fm = f(xp);
    xp[j] = x[j];
    J.col(j) = (fp - fm) / (2 * h);
  }
  return J;
}

void expect_near(const MatrixJ& exact, const MatrixJ& approx, double scale, double rel, const char* what) {
  EXPECT_LE((exact - approx).cwiseAbs().maxCoeff(), rel * scale) << what << "\nexact\n"
                                                                 << exact << "\napprox\n"
                                                                 << approx;
}

TEST(DynamicsJacobian, FdynAgainstCentralDifferencesAndInverseInertia) {
  std::mt19937 rng(11);
  Workspace ws;
  for (const RobotModel* m : models()) {
    ASSERT_EQ(m->generated, nullptr);
    const int n = m->n;
    for (int k = 0; k < 8; ++k) {
      const VectorJ q = random_q(rng, n), qd = speeds(rng, n), tau = 20 * random_q(rng, n, -1, 1);
      VectorJ qdd, expected;
      MatrixJ dq, dqd, dtau;
      ASSERT_TRUE(fdyn_jacobian(*m, q, qd, tau, qdd, dq, dqd, dtau));
      ASSERT_TRUE(fdyn(*m, ws, q, qd, tau, expected));
      const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
      EXPECT_LE((qdd - expected).cwiseAbs().maxCoeff(), 1e-12 * scale)
          << m->name;  // the same sums, to rounding

      const auto fdyn_of = [&](const VectorJ& qq, const VectorJ& vv, const VectorJ& tt) {
        VectorJ out;
        EXPECT_TRUE(fdyn(*m, ws, qq, vv, tt, out));
        return out;
      };
      const MatrixJ fd_q = central([&](const VectorJ& x) { return fdyn_of(x, qd, tau); }, q);
      const MatrixJ fd_qd = central([&](const VectorJ& x) { return fdyn_of(q, x, tau); }, qd);
      expect_near(dq, fd_q, std::max(scale, dq.cwiseAbs().maxCoeff()), 1e-8, "d qdd / d q");
      expect_near(dqd, fd_qd, std::max(scale, dqd.cwiseAbs().maxCoeff()), 1e-8, "d qdd / d qd");

      const MatrixJ Minv = inertia(*m, ws, q).inverse();  // LU, not the kernels' Cholesky
      expect_near(dtau, Minv, Minv.cwiseAbs().maxCoeff(), 1e-12, "d qdd / d tau");
    }
  }
}

TEST(DynamicsJacobian, RneAgainstCentralDifferencesAndInertia) {
  std::mt19937 rng(12);
  Workspace ws;
  for (const RobotModel* m : models()) {
    const int n = m->n;
    for (int k = 0; k < 8; ++k) {
      const VectorJ q = random_q(rng, n), qd = speeds(rng, n), qdd = random_q(rng, n);
      VectorJ tau;
      MatrixJ dq, dqd, dqdd;
      rne_jacobian(*m, q, qd, qdd, tau, dq, dqd, dqdd);
      const VectorJ expected = rne(*m, ws, q, qd, qdd);
      const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
      EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-12 * scale) << m->name;

      const MatrixJ fd_q = central([&](const VectorJ& x) { return VectorJ(rne(*m, ws, x, qd, qdd)); }, q);
      const MatrixJ fd_qd = central([&](const VectorJ& x) { return VectorJ(rne(*m, ws, q, x, qdd)); }, qd);
      expect_near(dq, fd_q, std::max(scale, dq.cwiseAbs().maxCoeff()), 1e-8, "d tau / d q");
      expect_near(dqd, fd_qd, std::max(scale, dqd.cwiseAbs().maxCoeff()), 1e-8, "d tau / d qd");
      const MatrixJ M = inertia(*m, ws, q);
      expect_near(dqdd, M, M.cwiseAbs().maxCoeff(), 1e-13, "d tau / d qdd");
    }
  }
}

// At qd = 0 exactly, no Coulomb level applies, and the derivative in qd is that branch's: the viscous
// friction alone, G^2 B on the diagonal of d tau / d qd at rest (the rigid-body terms are quadratic in qd).
TEST(DynamicsJacobian, AtRestTheSpeedDerivativeIsTheViscousFriction) {
  const RobotModel& m = testing::puma560();
  std::mt19937 rng(13);
  const VectorJ q = random_q(rng, m.n), z = VectorJ::Zero(m.n);
  VectorJ tau;
  MatrixJ dq, dqd, dqdd;
  rne_jacobian(m, q, z, z, tau, dq, dqd, dqdd);
  MatrixJ viscous = MatrixJ::Zero(m.n, m.n);
  for (int i = 0; i < m.n; ++i) viscous(i, i) = m.jf[static_cast<size_t>(i)].b_link;
  EXPECT_LE((dqd - viscous).cwiseAbs().maxCoeff(), 1e-12 * (1 + viscous.cwiseAbs().maxCoeff()));
}

}  // namespace
}  // namespace blocksim::robot
