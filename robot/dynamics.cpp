#include "robot/dynamics.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "robot/kernels/cholesky.hpp"
#include "robot/kernels/crba.hpp"
#include "robot/kernels/rne.hpp"
#include "robot/kinematics.hpp"

namespace blocksim::robot {

namespace {

using V3 = Eigen::Vector3d;

// The kernels of robot/kernels/ over doubles, on the model's joint frames.
void prepare(const RobotModel& m, Workspace& ws, JointIn q) {
  assert(q.size() == m.n);
  kernels::prepare(m.jf.data(), m.n, q.data(), ws.k);
}

// qd / qdd may be null (zero). kGravity: base accelerates at -g; kDrive: motor inertia and friction.
template <bool kGravity, bool kDrive>
void rne_prepared(const RobotModel& m, Workspace& ws, const double* qd, const double* qdd, double* tau) {
  const kernels::Vec3<double> g0 = kGravity ? kernels::vec3(m.gravity_in_frame0()) : kernels::Vec3<double>{};
  kernels::rne<kGravity, kDrive>(m.jf.data(), m.n, ws.k, g0, qd, qdd, tau);
}

// ws.M = M(q) with motor inertias.
void crba_prepared(const RobotModel& m, Workspace& ws) {
  ws.M.resize(m.n, m.n);
  kernels::crba(m.jf.data(), m.n, ws.k, ws.M);
}

// In-place Cholesky of the lower triangle of A; false when not positive definite.
bool cholesky(MatrixJ& A) {
  return kernels::cholesky(A, static_cast<int>(A.rows()));
}

void cholesky_solve(const MatrixJ& L, double* x, int n) {
  kernels::cholesky_solve(L, x, n);
}

}  // namespace

VectorJ rne(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd, JointIn qdd) {
  VectorJ tau(model.n);
  if (model.generated != nullptr) {
    model.generated->rne(model, q.data(), qd.data(), qdd.data(), tau.data());
    return tau;
  }
  prepare(model, ws, q);
  rne_prepared<true, true>(model, ws, qd.data(), qdd.data(), tau.data());
  return tau;
}

VectorJ gravload(const RobotModel& model, Workspace& ws, JointIn q) {
  VectorJ tau(model.n);
  if (model.generated != nullptr) {
    model.generated->gravload(model, q.data(), tau.data());
    return tau;
  }
  prepare(model, ws, q);
  rne_prepared<true, false>(model, ws, nullptr, nullptr, tau.data());
  return tau;
}

VectorJ coriolis(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd) {
  prepare(model, ws, q);
  VectorJ tau(model.n);
  rne_prepared<false, false>(model, ws, qd.data(), nullptr, tau.data());
  return tau;
}

VectorJ nonlinear(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd) {
  VectorJ tau(model.n);
  if (model.generated != nullptr) {
    model.generated->nonlinear(model, q.data(), qd.data(), tau.data());
    return tau;
  }
  prepare(model, ws, q);
  rne_prepared<true, false>(model, ws, qd.data(), nullptr, tau.data());
  return tau;
}

VectorJ friction(const RobotModel& model, JointIn qd) {
  VectorJ tau(model.n);
  for (int i = 0; i < model.n; ++i) {
    const JointFrame& j = model.jf[static_cast<size_t>(i)];
    const double v = qd[i];
    tau[i] = j.b_link * v + (v > 0 ? j.tc_pos_link : v < 0 ? j.tc_neg_link : 0.0);
  }
  return tau;
}

MatrixJ inertia(const RobotModel& model, Workspace& ws, JointIn q) {
  if (model.generated != nullptr) {
    ws.M.resize(model.n, model.n);
    model.generated->inertia(model, q.data(), ws.M.data());
    return ws.M;
  }
  prepare(model, ws, q);
  crba_prepared(model, ws);
  return ws.M;
}

// The memo (robot/factors_memo.hpp) is the caller's: nothing is kept here between calls.
VectorJ controller_torque(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd, JointIn v,
                          FactorsMemo* memo) {
  if (model.generated == nullptr) return rne(model, ws, q, qd, v);
  const int n = model.n;
  VectorJ tau(n);
  FactorsMemo scratch;
  FactorsMemo& m = memo != nullptr ? *memo : scratch;
  m.key = 0;  // while it is being written
  m.positive_definite =
      model.generated->controller_torque(model, q.data(), qd.data(), v.data(), tau.data(), m.factors.data());
  std::copy(q.data(), q.data() + n, m.q.begin());
  std::copy(qd.data(), qd.data() + n, m.qd.begin());
  m.n = n, m.key = model.generated_key;
  return tau;
}

bool fdyn(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd, JointIn tau, VectorJ& qdd,
          FactorsMemo* memo) {
  const int n = model.n;
  qdd.resize(n);
  if (model.generated != nullptr) {
    if (memo == nullptr) return model.generated->fdyn(model, q.data(), qd.data(), tau.data(), qdd.data());
    memo->taken = memo->holds(model.generated_key, n, q, qd);
    if (!memo->taken) {
      ++memo->misses;
      return model.generated->fdyn(model, q.data(), qd.data(), tau.data(), qdd.data());
    }
    ++memo->reuses;
    model.generated->solve(model, memo->factors.data(), tau.data(), qdd.data());
    return memo->positive_definite;
  }
  prepare(model, ws, q);
  rne_prepared<true, true>(model, ws, qd.data(), nullptr, qdd.data());  // C qd + g + F
  for (int i = 0; i < n; ++i) qdd[i] = tau[i] - qdd[i];
  crba_prepared(model, ws);
  if (!cholesky(ws.M)) return false;
  cholesky_solve(ws.M, qdd.data(), n);
  return true;
}

MatrixJ coriolis_matrix(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd) {
  const int n = model.n;
  // dM[k] = dM/dq_k by central differences; C_ij = sum_k 0.5 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k.
  std::array<MatrixJ, kMaxJoints> dM;
  VectorJ qq = q;
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    qq[k] = q[k] + h;
    const MatrixJ Mp = inertia(model, ws, qq);
    qq[k] = q[k] - h;
    const MatrixJ Mm = inertia(model, ws, qq);
    qq[k] = q[k];
    dM[static_cast<size_t>(k)] = (Mp - Mm) / (2 * h);
  }
  MatrixJ C = MatrixJ::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const auto kk = static_cast<size_t>(k), jj = static_cast<size_t>(j), ii = static_cast<size_t>(i);
        C(i, j) += 0.5 * (dM[kk](i, j) + dM[jj](i, k) - dM[ii](j, k)) * qd[k];
      }
  return C;
}

double kinetic_energy(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd) {
  const MatrixJ M = inertia(model, ws, q);
  return 0.5 * qd.dot(M * qd);
}

double potential_energy(const RobotModel& model, JointIn q) {
  LinkFrames fr;
  fkine_all(model, q, fr);
  double v = 0;
  for (int i = 0; i < model.n; ++i) {
    const Link& l = model.links[static_cast<size_t>(i)];
    const Pose& T = fr.link[static_cast<size_t>(i)];
    const V3 c = T.topLeftCorner<3, 3>() * l.com + T.topRightCorner<3, 1>();
    v -= l.mass * model.gravity.dot(c);
  }
  return v;
}

}  // namespace blocksim::robot
