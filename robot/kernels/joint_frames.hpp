#pragma once
// The joint frames of a call, over any scalar S: the only trigonometry of the dynamics (cos/sin of each joint
// angle, once), the frame origins, and the rotation between consecutive frames. A frame type F is the model's
// robot::JointFrame (double constants) or the code generator's frame of symbols: both have its fields.
#include <array>
#include <cmath>

#include "robot/kernels/vec3.hpp"
#include "robot/types.hpp"

namespace blocksim::robot::kernels {

// What prepare() computes and the recursions work in (Pinocchio's Data, per scalar).
template <class S>
struct State {
  std::array<S, kMaxJoints> ct{}, st{};           // cos/sin of the joint rotation about z
  std::array<Vec3<S>, kMaxJoints> p{};            // joint frame origin in the previous joint frame
  std::array<Vec3<S>, kMaxJoints> f{}, nn{};      // RNE: force and moment on each body
  std::array<S, kMaxJoints> mc{};                 // CRBA: composite masses,
  std::array<Vec3<S>, kMaxJoints> hc{};           // first moments,
  std::array<std::array<S, 6>, kMaxJoints> Ic{};  // inertias about the origin (xx yy zz xy yz xz)
};

// The joint-frame transform from frame i-1 to frame i is R = Rx(alpha) Rz(theta), origin p. These apply R and
// R^T to a vector with the 8 multiplications the DH structure needs, instead of a full 3x3 product.
template <class F, class C, class S>
Vec3<S> rot(const F& j, const C& ct, const C& st, const Vec3<S>& v) {  // R v   (frame i -> frame i-1)
  const S u0 = ct * v.x - st * v.y, u1 = st * v.x + ct * v.y;
  return {u0, j.ca * u1 - j.sa * v.z, j.sa * u1 + j.ca * v.z};
}
template <class F, class C, class S>
Vec3<S> rot_t(const F& j, const C& ct, const C& st, const Vec3<S>& v) {  // R^T v (frame i-1 -> frame i)
  const S u1 = j.ca * v.y + j.sa * v.z, u2 = -j.sa * v.y + j.ca * v.z;
  return {ct * v.x + st * u1, -st * v.x + ct * u1, u2};
}

// cos/sin of each joint angle and each joint frame's origin in the previous one, for joint positions q[0..n).
template <class S, class F>
void prepare(const F* jf, int n, const S* q, State<S>& s) {
  using std::cos, std::sin;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const F& j = jf[k];
    S d = j.fixed;
    if (j.revolute) {
      const S th = q[k] + j.offset;
      s.ct[k] = cos(th);
      s.st[k] = sin(th);
    } else {
      s.ct[k] = j.cf, s.st[k] = j.sf;
      d = q[k] + j.offset;
    }
    s.p[k] = {j.a, -j.sa * d, j.ca * d};
  }
}

}  // namespace blocksim::robot::kernels
