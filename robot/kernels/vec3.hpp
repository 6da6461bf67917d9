#pragma once
// The 3-vectors of the dynamics kernels, over any scalar: double (the generic kernels), a dual number
// (robot/dual.hpp: exact derivatives) or a symbol of the code generator (codegen/generator/expr_graph.hpp).
// Each operation is written out component by component, left to right, so that a scalar that records
// operations (the generator's) sees exactly the arithmetic a double sees. Mixed operands (a double frame
// constant times a dual number) give the type of their product.
#include <Eigen/Core>

namespace blocksim::robot::kernels {

template <class S>
struct Vec3 {
  S x, y, z;
};

template <class A, class B>
auto add(const Vec3<A>& u, const Vec3<B>& v) -> Vec3<decltype(u.x + v.x)> {
  return {u.x + v.x, u.y + v.y, u.z + v.z};
}
template <class A, class B>
auto scale(const A& s, const Vec3<B>& v) -> Vec3<decltype(s * v.x)> {
  return {s * v.x, s * v.y, s * v.z};
}
template <class A, class B>
auto cross(const Vec3<A>& u, const Vec3<B>& v) -> Vec3<decltype(u.x * v.x - u.x * v.x)> {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
template <class A, class B>
auto dot(const Vec3<A>& u, const Vec3<B>& v) -> decltype(u.x * v.x) {
  return u.x * v.x + u.y * v.y + u.z * v.z;
}

// A model's 3-vector as a kernel vector.
inline Vec3<double> vec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
template <class S>
const Vec3<S>& vec3(const Vec3<S>& v) {
  return v;
}

// I u for a 3x3 matrix with I(r, c), row by row, each row's sum left to right.
template <class M, class S>
auto times(const M& I, const Vec3<S>& u) -> Vec3<decltype(I(0, 0) * u.x)> {
  return {I(0, 0) * u.x + I(0, 1) * u.y + I(0, 2) * u.z, I(1, 0) * u.x + I(1, 1) * u.y + I(1, 2) * u.z,
          I(2, 0) * u.x + I(2, 1) * u.y + I(2, 2) * u.z};
}
// Over doubles, Eigen's own product, whose rounding the double results have always had (built for SSE2, it
// sums the first two rows left to right, as a packet, and the third as I20 u0 + (I21 u1 + I22 u2)).
inline Vec3<double> times(const Eigen::Matrix3d& I, const Vec3<double>& u) {
  const Eigen::Vector3d r = I * Eigen::Vector3d(u.x, u.y, u.z);
  return {r.x(), r.y(), r.z()};
}

// The scalar of value v in the context of `like` (a symbol needs its graph): for plain numbers, v itself.
inline double constant_like(double /*like*/, double v) {
  return v;
}

// t plus a drive's Coulomb friction at joint speed v: level `pos` when v > 0, `neg` when v < 0, nothing at 0.
inline void add_coulomb(double& t, double v, double pos, double neg) {
  if (v > 0) t += pos;
  if (v < 0) t += neg;
}

}  // namespace blocksim::robot::kernels
