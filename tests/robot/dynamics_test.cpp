// Invariants of the dynamics, on both shipped models and the reduced 3-joint arm: they hold for any correct
// rigid-body implementation, so they check ours without copying numbers from it.
#include <gtest/gtest.h>

#include "tests/robot/robot_test_helpers.hpp"

namespace blocksim::robot {
namespace {

using testing::random_q;

std::vector<const RobotModel*> models() {
  return testing::dynamics_models();
}

TEST(Dynamics, InertiaSymmetricPositiveDefinite) {
  std::mt19937 rng(1);
  Workspace ws;
  for (const RobotModel* m : models())
    for (int k = 0; k < 200; ++k) {
      const MatrixJ M = inertia(*m, ws, random_q(rng, m->n));
      EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14) << m->name;
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
      EXPECT_GT(es.eigenvalues().minCoeff(), 0) << m->name;
    }
}

TEST(Dynamics, RneAtRestIsGravload) {
  std::mt19937 rng(2);
  Workspace ws;
  for (const RobotModel* m : models())
    for (int k = 0; k < 50; ++k) {
      const VectorJ q = random_q(rng, m->n), z = VectorJ::Zero(m->n);
      EXPECT_LT((rne(*m, ws, q, z, z) - gravload(*m, ws, q)).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(Dynamics, RneIsSumOfTerms) {
  // rne(q, qd, qdd) = M qdd + C qd + g + F, with each term computed by its own routine (CRBA for M).
  std::mt19937 rng(3);
  Workspace ws;
  for (const RobotModel* m : models())
    for (int k = 0; k < 100; ++k) {
      const VectorJ q = random_q(rng, m->n), qd = random_q(rng, m->n), qdd = random_q(rng, m->n);
      const VectorJ lhs = rne(*m, ws, q, qd, qdd);
      const VectorJ rhs =
          inertia(*m, ws, q) * qdd + coriolis(*m, ws, q, qd) + gravload(*m, ws, q) + friction(*m, qd);
      EXPECT_LT((lhs - rhs).cwiseAbs().maxCoeff(), 1e-11 * (1 + lhs.cwiseAbs().maxCoeff())) << m->name;
      EXPECT_LT(
          (nonlinear(*m, ws, q, qd) - coriolis(*m, ws, q, qd) - gravload(*m, ws, q)).cwiseAbs().maxCoeff(),
          1e-11);
    }
}

TEST(Dynamics, InertiaColumnsAreUnitAccelerationTorques) {
  // Column j of M is the rigid torque for qdd = e_j at rest without gravity: checks CRBA against RNEA.
  std::mt19937 rng(4);
  Workspace ws;
  for (const RobotModel* m0 : models()) {
    RobotModel m = without_friction(*m0);
    m.gravity.setZero();
    finalize(m);
    const VectorJ q = random_q(rng, m.n), z = VectorJ::Zero(m.n);
    const MatrixJ M = inertia(m, ws, q);
    for (int j = 0; j < m.n; ++j) {
      const VectorJ e = VectorJ::Unit(m.n, j);
      EXPECT_LT((rne(m, ws, q, z, e) - M.col(j)).cwiseAbs().maxCoeff(), 1e-13) << m.name;
    }
  }
}

TEST(Dynamics, CoriolisMatrixReproducesVectorAndMdotMinus2CIsSkew) {
  std::mt19937 rng(5);
  Workspace ws;
  for (const RobotModel* m : models())
    for (int k = 0; k < 20; ++k) {
      const VectorJ q = random_q(rng, m->n), qd = random_q(rng, m->n);
      const MatrixJ C = coriolis_matrix(*m, ws, q, qd);
      EXPECT_LT((C * qd - coriolis(*m, ws, q, qd)).cwiseAbs().maxCoeff(), 1e-7) << m->name;
      // Mdot = dM/dt along qd, by central differences.
      const double h = 1e-6;
      const MatrixJ Mdot =
          (inertia(*m, ws, VectorJ(q + h * qd)) - inertia(*m, ws, VectorJ(q - h * qd))) / (2 * h);
      const MatrixJ N = Mdot - 2 * C;
      EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-7) << m->name;
      EXPECT_GT(N.cwiseAbs().maxCoeff(), 1e-3) << "trivially skew";
    }
}

TEST(Dynamics, FdynInvertsRne) {
  std::mt19937 rng(6);
  Workspace ws;
  for (const RobotModel* m : models())
    for (int k = 0; k < 100; ++k) {
      const VectorJ q = random_q(rng, m->n), qd = random_q(rng, m->n), qdd = random_q(rng, m->n);
      VectorJ out;
      ASSERT_TRUE(fdyn(*m, ws, q, qd, rne(*m, ws, q, qd, qdd), out));
      EXPECT_LT((out - qdd).cwiseAbs().maxCoeff(), 1e-9) << m->name;
    }
}

TEST(Dynamics, FdynReportsSingularInertia) {
  // A massless chain without motor inertia has M = 0: fdyn must say so instead of returning NaN.
  RobotModel m = rigid_only(testing::puma560());
  for (int i = 0; i < m.n; ++i) {
    m.links[static_cast<size_t>(i)].mass = 0;
    m.links[static_cast<size_t>(i)].inertia.setZero();
  }
  finalize(m);
  Workspace ws;
  VectorJ qdd;
  EXPECT_FALSE(fdyn(m, ws, VectorJ::Zero(6), VectorJ::Zero(6), VectorJ::Ones(6), qdd));
}

TEST(Dynamics, FrictionOpposesMotionWithToolboxScaling) {
  // Link side: G^2 B qd + |G| Tc(sign qd); joint 2 of the PUMA: B = 0.817e-3, G = 107.815, Tc = [0.126
  // -0.071].
  const RobotModel& m = testing::puma560();
  VectorJ qd = VectorJ::Zero(6);
  qd[1] = 2;
  EXPECT_NEAR(friction(m, qd)[1], 107.815 * 107.815 * 0.817e-3 * 2 + 107.815 * 0.126, 1e-12);
  qd[1] = -2;
  EXPECT_NEAR(friction(m, qd)[1], -107.815 * 107.815 * 0.817e-3 * 2 - 107.815 * 0.071, 1e-12);
  qd[1] = 0;
  EXPECT_EQ(friction(m, qd)[1], 0.0);
  EXPECT_EQ(friction(rigid_only(m), VectorJ::Ones(6)).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Dynamics, MotorInertiaOnTheDiagonal) {
  const RobotModel& m = testing::puma560();
  Workspace ws;
  const VectorJ q = *m.config("qn");
  const MatrixJ d = inertia(m, ws, q) - inertia(rigid_only(m), ws, q);
  for (int i = 0; i < 6; ++i) {
    const Link& l = m.links[static_cast<size_t>(i)];
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(d(i, j), i == j ? l.G * l.G * l.Jm : 0.0, 1e-14);
  }
}

TEST(Dynamics, PayloadRaisesGravloadAtQzByClosedForm) {
  // At qz the tool origin is at x = a2 + a3 = 0.4521 m from joint 2's (horizontal) axis and a3 = 0.0203 m
  // from joint 3's; joints 1 and 4 are vertical and the mass sits on joint 5's axis: extra torque m g x.
  const RobotModel& m = testing::puma560();
  const double mp = 2.5, g = 9.81;
  Workspace ws;
  const VectorJ qz = VectorJ::Zero(6);
  const VectorJ dg = gravload(with_payload(m, mp), ws, qz) - gravload(m, ws, qz);
  const double want[6] = {0, mp * g * 0.4521, mp * g * 0.0203, 0, 0, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(dg[i], want[i], 1e-12) << i;
  // 0.1 m along the tool z axis (= base z at qz): the lever arms do not change, joint 5 still sees nothing...
  const VectorJ dz = gravload(with_payload(m, mp, Eigen::Vector3d(0, 0, 0.1)), ws, qz) - gravload(m, ws, qz);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(dz[i], want[i], 1e-12) << i;
  // ...0.1 m along tool x does: joint 5 (axis -y through the wrist) gets m g 0.1, joints 2, 3 gain 0.1 m.
  const VectorJ dx = gravload(with_payload(m, mp, Eigen::Vector3d(0.1, 0, 0)), ws, qz) - gravload(m, ws, qz);
  const double want_x[6] = {0, mp * g * 0.5521, mp * g * 0.1203, 0, mp * g * 0.1, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(dx[i], want_x[i], 1e-12) << i;
}

TEST(Dynamics, ReducedModelMatchesLockedFullModel) {
  const RobotModel& full = testing::puma560();
  std::mt19937 rng(7);
  Workspace ws;
  for (int n : {1, 3, 5}) {
    for (int k = 0; k < 20; ++k) {
      const VectorJ locked = random_q(rng, 6 - n);
      const RobotModel red = reduced(full, n, locked);
      const VectorJ qr = random_q(rng, n);
      VectorJ qf(6);
      qf << qr, locked;
      const MatrixJ Mf = inertia(full, ws, qf), Mr = inertia(red, ws, qr);
      EXPECT_LT((Mf.topLeftCorner(n, n) - Mr).cwiseAbs().maxCoeff(), 1e-12) << n;
      EXPECT_LT((gravload(full, ws, qf).head(n) - gravload(red, ws, qr)).cwiseAbs().maxCoeff(), 1e-12) << n;
      // Velocity terms too, when the locked joints do not move.
      VectorJ qdf = VectorJ::Zero(6);
      const VectorJ qdr = random_q(rng, n);
      qdf.head(n) = qdr;
      EXPECT_LT((coriolis(full, ws, qf, qdf).head(n) - coriolis(red, ws, qr, qdr)).cwiseAbs().maxCoeff(),
                1e-12);
      EXPECT_LT((fkine(full, qf) - fkine(red, qr)).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

// Dormand-Prince 5(4) with step-size control, for the energy test (the engine's solver is not used here so
// that this test checks only the robot library).
template <class F>
void dopri5(F&& f, Eigen::VectorXd& y, double t_end, double rtol, double atol) {
  static const double c[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
  static const double a[7][6] = {{0},
                                 {1.0 / 5},
                                 {3.0 / 40, 9.0 / 40},
                                 {44.0 / 45, -56.0 / 15, 32.0 / 9},
                                 {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
                                 {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
                                 {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
  static const double b5[7] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0};
  static const double b4[7] = {5179.0 / 57600, 0,       7571.0 / 16695, 393.0 / 640, -92097.0 / 339200,
                               187.0 / 2100,   1.0 / 40};
  double t = 0, h = 1e-4;
  std::array<Eigen::VectorXd, 7> k;
  while (t < t_end) {
    h = std::min(h, t_end - t);
    for (int s = 0; s < 7; ++s) {
      Eigen::VectorXd ys = y;
      for (int j = 0; j < s; ++j) ys += h * a[s][j] * k[static_cast<size_t>(j)];
      k[static_cast<size_t>(s)] = f(t + c[s] * h, ys);
    }
    Eigen::VectorXd y5 = y, y4 = y;
    for (int s = 0; s < 7; ++s)
      y5 += h * b5[s] * k[static_cast<size_t>(s)], y4 += h * b4[s] * k[static_cast<size_t>(s)];
    const Eigen::VectorXd sc = (atol + rtol * y.cwiseAbs().cwiseMax(y5.cwiseAbs()).array()).matrix();
    const double err = ((y5 - y4).cwiseQuotient(sc)).cwiseAbs().maxCoeff();
    if (err <= 1) t += h, y = y5;
    h *= std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
  }
}

TEST(Dynamics, PassiveArmConservesEnergy) {
  // Released from rest at qn with no friction (motor inertias kept: a constant addition to M keeps the system
  // conservative), kinetic + potential energy stays constant while the arm swings under gravity.
  for (const RobotModel* m0 : {&testing::puma560(), &testing::puma560_paper()}) {
    const RobotModel m = without_friction(*m0);
    const int n = m.n;
    Workspace ws;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * n);
    y.head(n) = *m.config("qn");
    y[1] += 0.3, y[2] -= 0.5;  // start away from any balance
    auto energy = [&](const Eigen::VectorXd& s) {
      return kinetic_energy(m, ws, s.head(n), s.tail(n)) + potential_energy(m, s.head(n));
    };
    const double e0 = energy(y);
    const VectorJ zero = VectorJ::Zero(n);
    auto rhs = [&](double, const Eigen::VectorXd& s) {
      VectorJ qdd;
      EXPECT_TRUE(fdyn(m, ws, s.head(n), s.tail(n), zero, qdd));
      Eigen::VectorXd ds(2 * n);
      ds << s.tail(n), qdd;
      return ds;
    };
    // 5 s in 0.25 s pieces; the drift is measured against the largest kinetic energy seen (the energy that
    // was exchanged; the potential's zero is arbitrary).
    double ke_max = 0, drift = 0;
    for (int piece = 0; piece < 20; ++piece) {
      dopri5(rhs, y, 0.25, 1e-12, 1e-12);
      ke_max = std::max(ke_max, kinetic_energy(m, ws, y.head(n), y.tail(n)));
      drift = std::max(drift, std::abs(energy(y) - e0));
    }
    EXPECT_GT(ke_max, 1.0) << "the arm should be moving";
    EXPECT_LT(drift / ke_max, 1e-6) << m.name;
  }
}

TEST(Dynamics, GravloadIsGradientOfPotential) {
  std::mt19937 rng(8);
  Workspace ws;
  for (const RobotModel* m : models()) {
    const VectorJ q = random_q(rng, m->n);
    const VectorJ g = gravload(*m, ws, q);
    for (int i = 0; i < m->n; ++i) {
      VectorJ a = q, b = q;
      const double h = 1e-6;
      a[i] += h, b[i] -= h;
      EXPECT_NEAR(g[i], (potential_energy(*m, a) - potential_energy(*m, b)) / (2 * h), 1e-6)
          << m->name << " " << i;
    }
  }
}

}  // namespace
}  // namespace blocksim::robot

namespace blocksim::robot {
namespace {

TEST(Dynamics, PaperModelIsThePumaWithItsShoulderOffsetMirrored) {
  // puma560_paper.yaml claims: with puma560's shoulder offset moved to the paper's side (d3 = -0.14909), the
  // paper's d4 and a tool 56.25 mm past the wrist, the two files describe the same arm with
  // q_paper = s q for s = (+1, -1, -1, +1, -1, +1). Then the tool position, gravity load and inertia must map
  // exactly: g_paper(s q) = s g(q), M_paper(s q) = S M(q) S.
  RobotModel v = testing::puma560();
  v.links[2].d = -0.14909;
  v.links[3].d = 0.43307;
  v.tool(2, 3) = 0.05625;
  finalize(v);
  const RobotModel& p = testing::puma560_paper();
  VectorJ s(6);
  s << 1, -1, -1, 1, -1, 1;
  const MatrixJ S = s.asDiagonal();
  std::mt19937 rng(9);
  Workspace ws;
  for (int k = 0; k < 50; ++k) {
    const VectorJ q = testing::random_q(rng, 6);
    const VectorJ qp = s.cwiseProduct(q);
    EXPECT_LT((fkine(p, qp).topRightCorner<3, 1>() - fkine(v, q).topRightCorner<3, 1>()).norm(), 1e-12);
    EXPECT_LT((gravload(p, ws, qp) - s.cwiseProduct(gravload(v, ws, q))).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT((inertia(p, ws, qp) - S * inertia(v, ws, q) * S).cwiseAbs().maxCoeff(), 1e-12);
  }
}

}  // namespace
}  // namespace blocksim::robot
