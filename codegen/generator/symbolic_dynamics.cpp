#include "codegen/generator/symbolic_dynamics.hpp"

#include <cmath>

namespace blocksim::codegen {

namespace {

std::string jf(int k, const std::string& member) {
  return "m.jf[" + std::to_string(k) + "]." + member;
}

}  // namespace

SymbolicDynamics::SymbolicDynamics(const robot::RobotModel& model)
    : n_(model.n), standard_(model.convention == robot::Convention::Standard) {
  for (int k = 0; k < n_; ++k) {
    const robot::Link& l = model.links[static_cast<size_t>(k)];
    dh_.push_back({l.type == robot::JointType::Revolute, c(l.a), snapped(std::cos(l.alpha)),
                   snapped(std::sin(l.alpha)), c(l.d), c(l.theta), c(l.offset)});
  }
  const Eigen::Vector3d g0 = model.base.topLeftCorner<3, 3>().transpose() * model.gravity;
  gravity0_ = {c(g0.x()), c(g0.y()), c(g0.z())};
  for (int k = 0; k < n_; ++k) {
    const robot::JointFrame& j = model.jf[static_cast<size_t>(k)];
    Frame f;
    f.revolute = j.revolute;
    f.ca = snapped(j.ca), f.sa = snapped(j.sa), f.cf = snapped(j.cf), f.sf = snapped(j.sf);
    f.a = c(j.a), f.fixed = c(j.fixed), f.offset = c(j.offset);
    // The last link carries the payload and, in a reduced model, the locked links: its inertial data are
    // never assumed zero, so one generated model serves every such variant.
    const bool zeroable = k + 1 < n_;
    f.m = field(jf(k, "m"), j.m, zeroable);
    f.h = {field(jf(k, "h[0]"), j.h.x(), zeroable), field(jf(k, "h[1]"), j.h.y(), zeroable),
           field(jf(k, "h[2]"), j.h.z(), zeroable)};
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s)
        f.Io[r][s] =
            field(jf(k, "Io(" + std::to_string(r) + ", " + std::to_string(s) + ")"), j.Io(r, s), zeroable);
    f.jm = field(jf(k, "jm_link"), j.jm_link, false);
    f.b = field(jf(k, "b_link"), j.b_link, false);
    f.tc_pos = field(jf(k, "tc_pos_link"), j.tc_pos_link, false);
    f.tc_neg = field(jf(k, "tc_neg_link"), j.tc_neg_link, false);
    jf_.push_back(f);
  }
}

Sym SymbolicDynamics::field(const std::string& name, double value, bool may_be_zeroed) {
  if (may_be_zeroed && std::abs(value) <= kSnap) {
    zero_.push_back(name);
    return c(0);
  }
  return {&g_, g_.input(name)};
}

std::vector<Sym> SymbolicDynamics::arguments(const std::string& name) {
  std::vector<Sym> out;
  for (int i = 0; i < n_; ++i) out.push_back({&g_, g_.input(name + "[" + std::to_string(i) + "]")});
  return out;
}

SymbolicDynamics::V3 SymbolicDynamics::rot(const Frame& j, Sym ct, Sym st, const V3& v) {
  const Sym u0 = ct * v.x - st * v.y, u1 = st * v.x + ct * v.y;
  return {u0, j.ca * u1 - j.sa * v.z, j.sa * u1 + j.ca * v.z};
}

SymbolicDynamics::V3 SymbolicDynamics::rot_t(const Frame& j, Sym ct, Sym st, const V3& v) {
  const Sym u1 = j.ca * v.y + j.sa * v.z, u2 = -j.sa * v.y + j.ca * v.z;
  return {ct * v.x + st * u1, -st * v.x + ct * u1, u2};
}

void SymbolicDynamics::prepare(const std::vector<Sym>& q) {
  ct_.assign(static_cast<size_t>(n_), c(1));
  st_.assign(static_cast<size_t>(n_), c(0));
  p_.assign(static_cast<size_t>(n_), V3{c(0), c(0), c(0)});
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<size_t>(i);
    const Frame& j = jf_[k];
    Sym d = j.fixed;
    if (j.revolute) {
      const Sym th = q[k] + j.offset;
      ct_[k] = {&g_, g_.cos(th.id)};
      st_[k] = {&g_, g_.sin(th.id)};
    } else {
      ct_[k] = j.cf, st_[k] = j.sf;
      d = q[k] + j.offset;
    }
    p_[k] = {j.a, -j.sa * d, j.ca * d};
  }
}

std::vector<Sym> SymbolicDynamics::rne(const std::vector<Sym>& q, const std::vector<Sym>& qd,
                                       const std::vector<Sym>& qdd, bool gravity, bool drive) {
  prepare(q);
  const Sym zero = c(0);
  const V3 z3{zero, zero, zero};
  V3 w = z3, dw = z3, acc = gravity ? V3{-gravity0_.x, -gravity0_.y, -gravity0_.z} : z3;
  std::vector<V3> f(static_cast<size_t>(n_)), nn(static_cast<size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<size_t>(i);
    const Frame& j = jf_[k];
    const Sym ct = ct_[k], st = st_[k];
    const V3& p = p_[k];
    const Sym v = qd.empty() ? zero : qd[k], a = qdd.empty() ? zero : qdd[k];
    const V3 acc_prev = add(add(acc, cross(dw, p)), cross(w, cross(w, p)));
    acc = rot_t(j, ct, st, acc_prev);
    const V3 wp = rot_t(j, ct, st, w);
    const V3 dwp = rot_t(j, ct, st, dw);
    if (j.revolute) {
      w = {wp.x, wp.y, wp.z + v};
      dw = {dwp.x + v * wp.y, dwp.y - v * wp.x, dwp.z + a};
    } else {
      w = wp, dw = dwp;
      acc = add(acc, V3{c(2) * v * w.y, -c(2) * v * w.x, a});
    }
    const V3& h = j.h;
    f[k] = add(add(scale(j.m, acc), cross(dw, h)), cross(w, cross(w, h)));
    const auto Io_times = [&](const V3& u) {
      return V3{j.Io[0][0] * u.x + j.Io[0][1] * u.y + j.Io[0][2] * u.z,
                j.Io[1][0] * u.x + j.Io[1][1] * u.y + j.Io[1][2] * u.z,
                j.Io[2][0] * u.x + j.Io[2][1] * u.y + j.Io[2][2] * u.z};
    };
    nn[k] = add(add(Io_times(dw), cross(w, Io_times(w))), cross(h, acc));
  }
  std::vector<Sym> tau(static_cast<size_t>(n_));
  for (int i = n_ - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    if (i + 1 < n_) {
      const Frame& jc = jf_[k + 1];
      const V3 fc = rot(jc, ct_[k + 1], st_[k + 1], f[k + 1]);
      f[k] = add(f[k], fc);
      nn[k] = add(nn[k], add(rot(jc, ct_[k + 1], st_[k + 1], nn[k + 1]), cross(p_[k + 1], fc)));
    }
    const Frame& j = jf_[k];
    Sym t = j.revolute ? nn[k].z : f[k].z;
    if (drive) {
      const Sym v = qd.empty() ? zero : qd[k], a = qdd.empty() ? zero : qdd[k];
      t += j.jm * a + j.b * v;
      t = t + Sym{&g_, g_.coulomb(v.id, j.tc_pos.id, j.tc_neg.id)};
    }
    tau[k] = t;
  }
  return tau;
}

std::vector<Sym> SymbolicDynamics::inertia(const std::vector<Sym>& q) {
  prepare(q);
  return crba();
}

std::vector<Sym> SymbolicDynamics::crba() {
  using Sym6 = std::array<Sym, 6>;  // symmetric 3x3 as (xx, yy, zz, xy, yz, xz), as the generic kernel
  const auto n = static_cast<size_t>(n_);
  std::vector<Sym> mc(n);
  std::vector<V3> hc(n);
  std::vector<Sym6> Ic(n);
  for (size_t k = 0; k < n; ++k) {
    const Frame& j = jf_[k];
    mc[k] = j.m, hc[k] = j.h;
    Ic[k] = {j.Io[0][0], j.Io[1][1], j.Io[2][2], j.Io[0][1], j.Io[1][2], j.Io[0][2]};
  }
  const auto congruence = [&](const Frame& j, Sym cz, Sym sz, const Sym6& S) -> Sym6 {
    const Sym cc = cz * cz, ss = sz * sz, cs = cz * sz, two = c(2);
    const Sym xx = cc * S[0] - two * cs * S[3] + ss * S[1];
    const Sym yy = ss * S[0] + two * cs * S[3] + cc * S[1];
    const Sym xy = cs * (S[0] - S[1]) + (cc - ss) * S[3];
    const Sym xz = cz * S[5] - sz * S[4];
    const Sym yz = sz * S[5] + cz * S[4];
    const Sym zz = S[2];
    const Sym ca = j.ca, sa = j.sa, c2 = ca * ca, s2 = sa * sa, csa = ca * sa;
    return {xx,
            c2 * yy - two * csa * yz + s2 * zz,
            s2 * yy + two * csa * yz + c2 * zz,
            ca * xy - sa * xz,
            csa * (yy - zz) + (c2 - s2) * yz,
            sa * xy + ca * xz};
  };
  for (size_t k = n - 1; k >= 1; --k) {
    const Frame& j = jf_[k];
    const V3& p = p_[k];
    const Sym mass = mc[k], two = c(2);
    const V3 h = rot(j, ct_[k], st_[k], hc[k]);
    const Sym6 I = congruence(j, ct_[k], st_[k], Ic[k]);
    const V3 qv = add(h, scale(c(0.5) * mass, p));
    const Sym diag = two * dot(p, h) + mass * dot(p, p);
    Sym6& P = Ic[k - 1];
    P[0] += I[0] + diag - two * p.x * qv.x;
    P[1] += I[1] + diag - two * p.y * qv.y;
    P[2] += I[2] + diag - two * p.z * qv.z;
    P[3] += I[3] - p.x * qv.y - qv.x * p.y;
    P[4] += I[4] - p.y * qv.z - qv.y * p.z;
    P[5] += I[5] - p.x * qv.z - qv.x * p.z;
    mc[k - 1] += mass;
    hc[k - 1] = add(hc[k - 1], add(h, scale(mass, p)));
  }
  std::vector<Sym> M(n * n);
  const auto at = [&](size_t r, size_t col) -> Sym& { return M[col * n + r]; };
  for (size_t k = 0; k < n; ++k) {
    const V3& h = hc[k];
    const Sym6& I = Ic[k];
    const Sym zero = c(0);
    V3 nn, f;
    if (jf_[k].revolute) {
      nn = {I[5], I[4], I[2]}, f = {-h.y, h.x, zero};
      at(k, k) = nn.z + jf_[k].jm;
    } else {
      nn = {h.y, -h.x, zero}, f = {zero, zero, mc[k]};
      at(k, k) = f.z + jf_[k].jm;
    }
    for (size_t jj = k; jj > 0; --jj) {
      const Frame& jc = jf_[jj];
      f = rot(jc, ct_[jj], st_[jj], f);
      nn = add(rot(jc, ct_[jj], st_[jj], nn), cross(p_[jj], f));
      const Sym mij = jf_[jj - 1].revolute ? nn.z : f.z;
      at(k, jj - 1) = mij, at(jj - 1, k) = mij;
    }
  }
  return M;
}

// The sum of terms as a balanced tree: the same value as a running sum up to rounding, but a critical path of
// log2(n) additions instead of n, and these sums sit on the factorization's serial chain.
Sym SymbolicDynamics::tree_sum(std::vector<Sym> terms) {
  if (terms.empty()) return c(0);
  while (terms.size() > 1) {
    std::vector<Sym> next;
    for (size_t i = 0; i + 1 < terms.size(); i += 2) next.push_back(terms[i] + terms[i + 1]);
    if (terms.size() % 2 == 1) next.push_back(terms.back());
    terms = std::move(next);
  }
  return terms.front();
}

std::vector<Sym> SymbolicDynamics::fdyn(const std::vector<Sym>& q, const std::vector<Sym>& qd,
                                        const std::vector<Sym>& tau, std::vector<Sym>& pivots) {
  const Terms t = terms(q, qd);
  const Factors f = factor(t.M);
  pivots = f.pivots;
  return substitute(f, t.h, tau);
}

SymbolicDynamics::Terms SymbolicDynamics::terms(const std::vector<Sym>& q, const std::vector<Sym>& qd) {
  Terms t;
  t.h = rne(q, qd, {}, true, true);  // prepares the joint frames for crba() too
  t.M = crba();
  return t;
}

std::vector<Sym> SymbolicDynamics::applied(const Terms& t, const std::vector<Sym>& v) {
  const auto n = static_cast<size_t>(n_);
  std::vector<Sym> tau(n);
  for (size_t i = 0; i < n; ++i) {
    std::vector<Sym> sum{t.h[i]};
    for (size_t j = 0; j < n; ++j) sum.push_back(t.M[j * n + i] * v[j]);
    tau[i] = tree_sum(sum);
  }
  return tau;
}

// M = L D L^T (L unit lower triangular) rather than the generic kernel's Cholesky L L^T: no square root on
// the serial chain from one column to the next, one reciprocal per column, and the inner sums as balanced
// trees. And the joints in reverse, from the tip to the base (the order of Featherstone's LTDL): the
// composite-inertia recursion finishes the tip's entries of M first and the base's last, so the
// factorization starts while the rest of M is still being computed. Straight-line code is bound by that
// chain's latency, not by its operation count, so this is where the time goes. The pivots are those of this
// order; all are positive exactly when M is positive definite, in any order. The results differ from the
// generic kernel's by rounding only (tests/codegen/generated_dynamics_test.cpp).
SymbolicDynamics::Factors SymbolicDynamics::factor(const std::vector<Sym>& M) {
  const auto n = static_cast<size_t>(n_);
  const auto A = [&](size_t r, size_t col) { return M[tip_first(col) * n + tip_first(r)]; };
  Factors f;
  f.L.assign(n * n, c(0));
  f.inv.resize(n);
  std::vector<Sym> W(n * n);  // W(i, j) = L(i, j) D_j, column-major
  const auto at = [n](std::vector<Sym>& X, size_t r, size_t col) -> Sym& { return X[col * n + r]; };
  for (size_t j = 0; j < n; ++j) {
    std::vector<Sym> sum;
    for (size_t k = 0; k < j; ++k) sum.push_back(at(W, j, k) * at(f.L, j, k));
    const Sym d = A(j, j) - tree_sum(sum);
    f.pivots.push_back(d);
    f.inv[j] = c(1) / d;
    for (size_t i = j + 1; i < n; ++i) {
      sum.clear();
      for (size_t k = 0; k < j; ++k) sum.push_back(at(W, i, k) * at(f.L, j, k));
      at(W, i, j) = A(i, j) - tree_sum(sum);
      at(f.L, i, j) = at(W, i, j) * f.inv[j];
    }
  }
  return f;
}

std::vector<Sym> SymbolicDynamics::substitute(const Factors& f, const std::vector<Sym>& h,
                                              const std::vector<Sym>& tau) {
  const auto n = static_cast<size_t>(n_);
  const auto L = [&](size_t r, size_t col) { return f.L[col * n + r]; };
  std::vector<Sym> x(n);
  for (size_t i = 0; i < n; ++i) {  // L y = b, b = tau - h
    std::vector<Sym> sum;
    for (size_t k = 0; k < i; ++k) sum.push_back(L(i, k) * x[k]);
    x[i] = (tau[tip_first(i)] - h[tip_first(i)]) - tree_sum(sum);
  }
  for (size_t i = 0; i < n; ++i) x[i] = x[i] * f.inv[i];  // D z = y
  for (size_t i = n; i-- > 0;) {                          // L^T x = z
    std::vector<Sym> sum;
    for (size_t k = i + 1; k < n; ++k) sum.push_back(L(k, i) * x[k]);
    x[i] = x[i] - tree_sum(sum);
  }
  std::vector<Sym> qdd(n);
  for (size_t i = 0; i < n; ++i) qdd[tip_first(i)] = x[i];
  return qdd;
}

std::vector<Sym> SymbolicDynamics::flatten(const std::vector<Sym>& h, const Factors& f) const {
  const auto n = static_cast<size_t>(n_);
  std::vector<Sym> out = h;
  for (size_t j = 0; j < n; ++j)
    for (size_t i = j + 1; i < n; ++i) out.push_back(f.L[j * n + i]);
  out.insert(out.end(), f.inv.begin(), f.inv.end());
  return out;
}

std::vector<Sym> SymbolicDynamics::substitute_from(const std::string& name, const std::vector<Sym>& like,
                                                   const std::vector<Sym>& tau) {
  const auto n = static_cast<size_t>(n_);
  std::vector<Sym> flat;
  for (size_t i = 0; i < like.size(); ++i) {
    const Node& node = g_.node(like[i].id);
    flat.push_back(node.op == Op::Const ? c(node.value)
                                        : Sym{&g_, g_.input(name + "[" + std::to_string(i) + "]")});
  }
  const std::vector<Sym> h(flat.begin(), flat.begin() + static_cast<std::ptrdiff_t>(n));
  Factors f;
  f.L.assign(n * n, c(0));
  size_t k = n;
  for (size_t j = 0; j < n; ++j)
    for (size_t i = j + 1; i < n; ++i) f.L[j * n + i] = flat[k++];
  f.inv.assign(flat.begin() + static_cast<std::ptrdiff_t>(k), flat.end());
  return substitute(f, h, tau);
}

SymbolicDynamics::Pose4 SymbolicDynamics::link_transform(const DhRow& l, Sym q) {
  const Sym theta = l.revolute ? q + l.offset : l.theta;
  const Sym d = l.revolute ? l.d : q + l.offset;
  const Sym ct{&g_, g_.cos(theta.id)}, st{&g_, g_.sin(theta.id)}, ca = l.ca, sa = l.sa;
  const Sym zero = c(0), one = c(1);
  if (standard_) {  // Rz(theta) Tz(d) Tx(a) Rx(alpha), as robot::link_transform (columns here)
    return {ct,      st,       zero, zero, -st * ca, ct * ca,  sa, zero,
            st * sa, -ct * sa, ca,   zero, l.a * ct, l.a * st, d,  one};
  }
  // Rx(alpha) Tx(a) Rz(theta) Tz(d)
  return {ct,   st * ca, st * sa, zero, -st, ct * ca, ct * sa, zero,
          zero, -sa,     ca,      zero, l.a, -sa * d, ca * d,  one};
}

SymbolicDynamics::Pose4 SymbolicDynamics::product(const Pose4& A, const Pose4& B) {
  Pose4 C;
  for (int col = 0; col < 4; ++col)
    for (int r = 0; r < 4; ++r) {
      Sym s = A[static_cast<size_t>(r)] * B[static_cast<size_t>(4 * col)];
      for (int k = 1; k < 4; ++k)
        s += A[static_cast<size_t>(4 * k + r)] * B[static_cast<size_t>(4 * col + k)];
      C[static_cast<size_t>(4 * col + r)] = s;
    }
  return C;
}

SymbolicDynamics::Pose4 SymbolicDynamics::pose_field(const std::string& name) {
  Pose4 P;
  for (int col = 0; col < 4; ++col)
    for (int r = 0; r < 4; ++r) {
      const std::string entry = name + "(" + std::to_string(r) + ", " + std::to_string(col) + ")";
      P[static_cast<size_t>(4 * col + r)] = r < 3 ? Sym{&g_, g_.input(entry)} : c(col == 3 ? 1.0 : 0.0);
    }
  return P;
}

std::vector<Sym> SymbolicDynamics::fkine(const std::vector<Sym>& q) {
  Pose4 T = pose_field("m.base");
  for (int i = 0; i < n_; ++i)
    T = product(T, link_transform(dh_[static_cast<size_t>(i)], q[static_cast<size_t>(i)]));
  T = product(T, pose_field("m.tool"));
  return {T.begin(), T.end()};
}

}  // namespace blocksim::codegen
