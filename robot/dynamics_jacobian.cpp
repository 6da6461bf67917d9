#include "robot/dynamics_jacobian.hpp"

#include <array>
#include <cassert>

#include "robot/dual.hpp"
#include "robot/kernels/cholesky.hpp"
#include "robot/kernels/crba.hpp"
#include "robot/kernels/rne.hpp"

namespace blocksim::robot {

namespace {

// One dual number carries the derivatives with respect to all 3 n inputs: x, then y, then z (n each).
constexpr int kInputs = 3 * kMaxJoints;
using D = Dual<kInputs>;

struct DualMatrix {  // n x n, column-major, at most kMaxJoints
  std::array<D, kMaxJoints * kMaxJoints> e{};
  D& operator()(int r, int c) { return e[static_cast<size_t>(c * kMaxJoints + r)]; }
  const D& operator()(int r, int c) const { return e[static_cast<size_t>(c * kMaxJoints + r)]; }
};

// The three inputs as dual numbers, each one of the seeded variables, and the joint frames at q = a.
struct Seeded {
  std::array<D, kMaxJoints> x, y, z;
  kernels::State<D> s;
  Seeded(const RobotModel& m, JointIn a, JointIn b, JointIn c) {
    const int n = m.n;
    assert(a.size() == n && b.size() == n && c.size() == n);
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<size_t>(i);
      x[k] = D::variable(a[i], i), y[k] = D::variable(b[i], n + i), z[k] = D::variable(c[i], 2 * n + i);
    }
    kernels::prepare(m.jf.data(), n, x.data(), s);
  }
};

// value[i] and the gradients of out[0..n) by their three blocks of variables.
void unpack(int n, const D* out, VectorJ& value, MatrixJ& dx, MatrixJ& dy, MatrixJ& dz) {
  value.resize(n), dx.resize(n, n), dy.resize(n, n), dz.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const D& o = out[i];
    value[i] = o.v;
    for (int j = 0; j < n; ++j)
      dx(i, j) = o.d[static_cast<size_t>(j)], dy(i, j) = o.d[static_cast<size_t>(n + j)],
            dz(i, j) = o.d[static_cast<size_t>(2 * n + j)];
  }
}

}  // namespace

bool fdyn_jacobian(const RobotModel& model, JointIn q, JointIn qd, JointIn tau, VectorJ& qdd,
                   MatrixJ& dqdd_dq, MatrixJ& dqdd_dqd, MatrixJ& dqdd_dtau) {
  const int n = model.n;
  Seeded in(model, q, qd, tau);
  std::array<D, kMaxJoints> x;
  kernels::rne<true, true>(model.jf.data(), n, in.s, kernels::vec3(model.gravity_in_frame0()), in.y.data(),
                           static_cast<const D*>(nullptr), x.data());
  for (int i = 0; i < n; ++i)
    x[static_cast<size_t>(i)] = in.z[static_cast<size_t>(i)] - x[static_cast<size_t>(i)];
  DualMatrix M;
  kernels::crba(model.jf.data(), n, in.s, M);
  if (!kernels::cholesky(M, n)) return false;
  kernels::cholesky_solve(M, x.data(), n);
  unpack(n, x.data(), qdd, dqdd_dq, dqdd_dqd, dqdd_dtau);
  return true;
}

void rne_jacobian(const RobotModel& model, JointIn q, JointIn qd, JointIn qdd, VectorJ& tau, MatrixJ& dtau_dq,
                  MatrixJ& dtau_dqd, MatrixJ& dtau_dqdd) {
  Seeded in(model, q, qd, qdd);
  std::array<D, kMaxJoints> t;
  kernels::rne<true, true>(model.jf.data(), model.n, in.s, kernels::vec3(model.gravity_in_frame0()),
                           in.y.data(), in.z.data(), t.data());
  unpack(model.n, t.data(), tau, dtau_dq, dtau_dqd, dtau_dqdd);
}

}  // namespace blocksim::robot
