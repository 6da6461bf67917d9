// The PUMA 560 under ISMC, linearised from the torque to the joint angles with the loop opened at the
// torque, against the robot library itself: the rows of q'' are B = M(q)^-1 and, from M(q) q'' + h(q, q') = tau
// - F(q') at fixed tau, dq''/dq = -M^-1 d rne(q, q', q''_0) / dq, here by central differences of rne at 1e-6.
#include <gtest/gtest.h>

#include <algorithm>

#include "robot/dynamics.hpp"
#include "robot/loader.hpp"
#include "tests/design/design_helpers.hpp"

namespace blocksim::testing {
namespace {

TEST(PumaLinearize, MatchesTheInertiaAndTheRneDerivatives) {
  const std::string src = BLOCKSIM_SOURCE_DIR;
  auto d = Diagram::load(src + "/diagrams/puma560/ismc_6dof.yaml");
  design::LinearizeOptions o;
  o.in = {"ctrl.tau"}, o.out = {"plant/arm.q"}, o.open = {"ctrl.tau"}, o.at = 0.5;
  design::DiagramFunction f(d, o, d->solver());
  const auto& names = f.state_names();
  const auto at = std::find(names.begin(), names.end(), "plant/arm.x[0]");
  ASSERT_NE(at, names.end());
  const long q0 = at - names.begin(), qd0 = q0 + 6;
  const Eigen::VectorXd x = f.x0(), u = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd fx, y;
  f.eval(x, u, fx, y);
  const Eigen::VectorXd q = x.segment(q0, 6), qd = x.segment(qd0, 6), qdd = fx.segment(qd0, 6);
  ASSERT_GT(q.norm(), 0.1);  // a pose away from the start
  const design::LinearModel m = f.linearize(x, u);

  const robot::RobotModel arm = robot::load_robot(src + "/diagrams/robots/puma560.yaml");
  robot::Workspace ws;
  const Eigen::MatrixXd Minv = robot::inertia(arm, ws, q).inverse();
  const Eigen::MatrixXd B = m.B.block(qd0, 0, 6, 6);
  EXPECT_LT((B - Minv).cwiseAbs().maxCoeff(), 1e-6 * Minv.cwiseAbs().maxCoeff()) << B << "\n\n" << Minv;

  Eigen::MatrixXd dR(6, 6);
  const double h = 1e-6;
  for (int j = 0; j < 6; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h, qm[j] -= h;
    dR.col(j) = (robot::rne(arm, ws, qp, qd, qdd) - robot::rne(arm, ws, qm, qd, qdd)) / (2 * h);
  }
  const Eigen::MatrixXd want = -Minv * dR, got = m.A.block(qd0, q0, 6, 6);
  EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-5 * want.cwiseAbs().maxCoeff()) << got << "\n\n" << want;
  // q' = q'' integrates: the rows of q are the identity on q'.
  EXPECT_LT((m.A.block(q0, qd0, 6, 6) - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((m.C.block(0, q0, 6, 6) - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-8);
}

}  // namespace
}  // namespace blocksim::testing
