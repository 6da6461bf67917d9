#include "codegen/generator/symbolic_dynamics.hpp"

#include <cmath>

#include "robot/kernels/crba.hpp"
#include "robot/kernels/dh.hpp"
#include "robot/kernels/rne.hpp"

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
  const Eigen::Vector3d g0 = model.gravity_in_frame0();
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
        f.Io.e[r][s] =
            field(jf(k, "Io(" + std::to_string(r) + ", " + std::to_string(s) + ")"), j.Io(r, s), zeroable);
    f.jm_link = field(jf(k, "jm_link"), j.jm_link, false);
    f.b_link = field(jf(k, "b_link"), j.b_link, false);
    f.tc_pos_link = field(jf(k, "tc_pos_link"), j.tc_pos_link, false);
    f.tc_neg_link = field(jf(k, "tc_neg_link"), j.tc_neg_link, false);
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

// The robot library's kernels, run over symbols on the folded frames.
void SymbolicDynamics::prepare(const std::vector<Sym>& q) {
  robot::kernels::prepare(jf_.data(), n_, q.data(), k_);
}

std::vector<Sym> SymbolicDynamics::rne(const std::vector<Sym>& q, const std::vector<Sym>& qd,
                                       const std::vector<Sym>& qdd, bool gravity, bool drive) {
  prepare(q);
  const Sym* v = qd.empty() ? nullptr : qd.data();
  const Sym* a = qdd.empty() ? nullptr : qdd.data();
  std::vector<Sym> tau(static_cast<size_t>(n_));
  using robot::kernels::rne;
  if (gravity && drive) rne<true, true>(jf_.data(), n_, k_, gravity0_, v, a, tau.data());
  if (gravity && !drive) rne<true, false>(jf_.data(), n_, k_, gravity0_, v, a, tau.data());
  if (!gravity && drive) rne<false, true>(jf_.data(), n_, k_, gravity0_, v, a, tau.data());
  if (!gravity && !drive) rne<false, false>(jf_.data(), n_, k_, gravity0_, v, a, tau.data());
  return tau;
}

std::vector<Sym> SymbolicDynamics::inertia(const std::vector<Sym>& q) {
  prepare(q);
  return crba();
}

std::vector<Sym> SymbolicDynamics::crba() {
  const auto n = static_cast<size_t>(n_);
  std::vector<Sym> M(n * n);
  struct ColumnMajor {
    std::vector<Sym>& M;
    size_t n;
    Sym& operator()(int r, int col) { return M[static_cast<size_t>(col) * n + static_cast<size_t>(r)]; }
  } at{M, n};
  robot::kernels::crba(jf_.data(), n_, k_, at);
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
  for (int i = 0; i < n_; ++i) {
    const DhRow& l = dh_[static_cast<size_t>(i)];
    Pose4 A;
    robot::kernels::dh_transform(standard_, l.revolute, l.a, l.ca, l.sa, l.d, l.theta, l.offset,
                                 q[static_cast<size_t>(i)], A.data());
    T = product(T, A);
  }
  T = product(T, pose_field("m.tool"));
  return {T.begin(), T.end()};
}

}  // namespace blocksim::codegen
