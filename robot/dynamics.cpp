#include "robot/dynamics.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "robot/kinematics.hpp"

namespace blocksim::robot {

namespace {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

// The joint-frame transform from frame i-1 to frame i is R = Rx(alpha) Rz(theta), origin p. These apply R and
// R^T to a vector with the 8 multiplications the DH structure needs, instead of a full 3x3 product.
inline V3 rot(const JointFrame& j, double ct, double st, const V3& v) {  // R v   (frame i -> frame i-1)
  const double u0 = ct * v.x() - st * v.y(), u1 = st * v.x() + ct * v.y();
  return {u0, j.ca * u1 - j.sa * v.z(), j.sa * u1 + j.ca * v.z()};
}
inline V3 rot_t(const JointFrame& j, double ct, double st, const V3& v) {  // R^T v (frame i-1 -> frame i)
  const double u1 = j.ca * v.y() + j.sa * v.z(), u2 = -j.sa * v.y() + j.ca * v.z();
  return {ct * v.x() + st * u1, -st * v.x() + ct * u1, u2};
}

// The only trigonometry of a call: cos/sin of each joint angle, and the joint frame origins.
void prepare(const RobotModel& m, Workspace& ws, JointIn q) {
  assert(q.size() == m.n);
  for (int i = 0; i < m.n; ++i) {
    const JointFrame& j = m.jf[static_cast<size_t>(i)];
    double d = j.fixed;
    if (j.revolute) {
      const double th = q[i] + j.offset;
      ws.ct[static_cast<size_t>(i)] = std::cos(th);
      ws.st[static_cast<size_t>(i)] = std::sin(th);
    } else {
      ws.ct[static_cast<size_t>(i)] = j.cf;
      ws.st[static_cast<size_t>(i)] = j.sf;
      d = q[i] + j.offset;
    }
    ws.p[static_cast<size_t>(i)] = V3(j.a, -j.sa * d, j.ca * d);
  }
}

V3 gravity_in_frame0(const RobotModel& m) {
  return m.base.topLeftCorner<3, 3>().transpose() * m.gravity;
}

// Recursive Newton-Euler over prepared joint frames, classical accelerations, forces about each joint frame
// origin. qd / qdd may be null (zero). kGravity: base accelerates at -g; kDrive: motor inertia and friction.
template <bool kGravity, bool kDrive>
void rne_prepared(const RobotModel& m, Workspace& ws, const double* qd, const double* qdd, double* tau) {
  const int n = m.n;
  V3 w = V3::Zero(), dw = V3::Zero(), acc = kGravity ? V3(-gravity_in_frame0(m)) : V3::Zero();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const JointFrame& j = m.jf[k];
    const double ct = ws.ct[k], st = ws.st[k];
    const V3& p = ws.p[k];
    const double v = qd ? qd[i] : 0.0, a = qdd ? qdd[i] : 0.0;
    // Acceleration of this frame's origin, in the previous frame, then everything rotated into this frame.
    const V3 acc_prev = acc + dw.cross(p) + w.cross(w.cross(p));
    acc = rot_t(j, ct, st, acc_prev);
    const V3 wp = rot_t(j, ct, st, w);
    const V3 dwp = rot_t(j, ct, st, dw);
    if (j.revolute) {
      w = V3(wp.x(), wp.y(), wp.z() + v);
      dw = V3(dwp.x() + v * wp.y(), dwp.y() - v * wp.x(), dwp.z() + a);  // dwp + wp x (v z) + a z
    } else {
      w = wp, dw = dwp;
      acc += V3(2 * v * w.y(), -2 * v * w.x(), a);  // 2 w x (v z) + a z
    }
    // Newton-Euler of the body about the frame origin: f = m a + dw x h + w x (w x h),
    // n = Io dw + w x (Io w) + h x a.
    const V3& h = j.h;
    ws.f[k] = j.m * acc + dw.cross(h) + w.cross(w.cross(h));
    ws.nn[k] = j.Io * dw + w.cross(j.Io * w) + h.cross(acc);
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    if (i + 1 < n) {
      const JointFrame& jc = m.jf[k + 1];
      const V3 fc = rot(jc, ws.ct[k + 1], ws.st[k + 1], ws.f[k + 1]);
      ws.f[k] += fc;
      ws.nn[k] += rot(jc, ws.ct[k + 1], ws.st[k + 1], ws.nn[k + 1]) + ws.p[k + 1].cross(fc);
    }
    const JointFrame& j = m.jf[k];
    double t = j.revolute ? ws.nn[k].z() : ws.f[k].z();
    if constexpr (kDrive) {
      const double v = qd ? qd[i] : 0.0, a = qdd ? qdd[i] : 0.0;
      t += j.jm_link * a + j.b_link * v;
      if (v > 0) t += j.tc_pos_link;
      if (v < 0) t += j.tc_neg_link;
    }
    tau[i] = t;
  }
}

// Symmetric 3x3 as (xx, yy, zz, xy, yz, xz).
using Sym3 = std::array<double, 6>;
inline Sym3 to_sym(const M3& I) {
  return {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(1, 2), I(0, 2)};
}

// R S R^T for R = Rx(alpha) Rz(theta): two plane rotations of a symmetric matrix (about 40 flops instead of
// the 90 of two general 3x3 products).
inline Sym3 congruence(const JointFrame& j, double c, double s, const Sym3& S) {
  const double cc = c * c, ss = s * s, cs = c * s;
  // Rz(theta) S Rz(theta)^T
  const double xx = cc * S[0] - 2 * cs * S[3] + ss * S[1];
  const double yy = ss * S[0] + 2 * cs * S[3] + cc * S[1];
  const double xy = cs * (S[0] - S[1]) + (cc - ss) * S[3];
  const double xz = c * S[5] - s * S[4];
  const double yz = s * S[5] + c * S[4];
  const double zz = S[2];
  // Rx(alpha) (.) Rx(alpha)^T
  const double ca = j.ca, sa = j.sa, c2 = ca * ca, s2 = sa * sa, csa = ca * sa;
  return {xx,
          c2 * yy - 2 * csa * yz + s2 * zz,
          s2 * yy + 2 * csa * yz + c2 * zz,
          ca * xy - sa * xz,
          csa * (yy - zz) + (c2 - s2) * yz,
          sa * xy + ca * xz};
}

// Composite rigid body algorithm over prepared joint frames: ws.M = M(q) with motor inertias.
void crba_prepared(const RobotModel& m, Workspace& ws) {
  const int n = m.n;
  ws.M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    ws.mc[k] = m.jf[k].m, ws.hc[k] = m.jf[k].h, ws.Ic[k] = to_sym(m.jf[k].Io);
  }
  // Fold each composite into its parent: rotate into the parent frame, then move the origin by p:
  // I += (2 p.h + m p.p) 1 - p h' - h p' - m p p'   (h already rotated), h += m p.
  for (int i = n - 1; i >= 1; --i) {
    const auto k = static_cast<size_t>(i);
    const JointFrame& j = m.jf[k];
    const V3& p = ws.p[k];
    const double mass = ws.mc[k];
    const V3 h = rot(j, ws.ct[k], ws.st[k], ws.hc[k]);
    const Sym3 I = congruence(j, ws.ct[k], ws.st[k], ws.Ic[k]);
    const V3 q = h + 0.5 * mass * p;  // p h' + h p' + m p p' = p q' + q p'
    const double diag = 2 * p.dot(h) + mass * p.squaredNorm();
    Sym3& P = ws.Ic[k - 1];
    P[0] += I[0] + diag - 2 * p.x() * q.x();
    P[1] += I[1] + diag - 2 * p.y() * q.y();
    P[2] += I[2] + diag - 2 * p.z() * q.z();
    P[3] += I[3] - p.x() * q.y() - q.x() * p.y();
    P[4] += I[4] - p.y() * q.z() - q.y() * p.z();
    P[5] += I[5] - p.x() * q.z() - q.x() * p.z();
    ws.mc[k - 1] += mass;
    ws.hc[k - 1] += h + mass * p;
  }
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const V3& h = ws.hc[k];
    const Sym3& I = ws.Ic[k];
    V3 nn, f;
    if (m.jf[k].revolute) {
      nn = V3(I[5], I[4], I[2]), f = V3(-h.y(), h.x(), 0);  // composite inertia times (z, 0)
      ws.M(i, i) = nn.z() + m.jf[k].jm_link;
    } else {
      nn = V3(h.y(), -h.x(), 0), f = V3(0, 0, ws.mc[k]);  // times (0, z)
      ws.M(i, i) = f.z() + m.jf[k].jm_link;
    }
    for (int jj = i; jj > 0; --jj) {  // carry that force down to each joint below
      const auto c = static_cast<size_t>(jj);
      const JointFrame& jc = m.jf[c];
      f = rot(jc, ws.ct[c], ws.st[c], f);
      nn = rot(jc, ws.ct[c], ws.st[c], nn) + ws.p[c].cross(f);
      const double mij = m.jf[c - 1].revolute ? nn.z() : f.z();
      ws.M(i, jj - 1) = mij, ws.M(jj - 1, i) = mij;
    }
  }
}

// In-place Cholesky of the lower triangle of ws.M; false when not positive definite.
bool cholesky(MatrixJ& A) {
  const int n = static_cast<int>(A.rows());
  for (int j = 0; j < n; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0) || !std::isfinite(d)) return false;
    d = std::sqrt(d);
    A(j, j) = d;
    const double inv = 1.0 / d;
    for (int i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (int k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s * inv;
    }
  }
  return true;
}

void cholesky_solve(const MatrixJ& L, double* x, int n) {
  for (int i = 0; i < n; ++i) {
    double s = x[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * x[k];
    x[i] = s / L(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = x[i];
    for (int k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s / L(i, i);
  }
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
