#pragma once
// The composite rigid body algorithm over prepared joint frames (joint_frames.hpp), over any scalar S.
#include "robot/kernels/joint_frames.hpp"

namespace blocksim::robot::kernels {

// Symmetric 3x3 as (xx, yy, zz, xy, yz, xz).
template <class S>
using Sym3 = std::array<S, 6>;

// R S R^T for R = Rx(alpha) Rz(theta): two plane rotations of a symmetric matrix (about 40 flops instead of
// the 90 of two general 3x3 products).
template <class F, class S>
Sym3<S> congruence(const F& j, const S& c, const S& s, const Sym3<S>& I) {
  const S cc = c * c, ss = s * s, cs = c * s, two = constant_like(c, 2.0);
  // Rz(theta) I Rz(theta)^T
  const S xx = cc * I[0] - two * cs * I[3] + ss * I[1];
  const S yy = ss * I[0] + two * cs * I[3] + cc * I[1];
  const S xy = cs * (I[0] - I[1]) + (cc - ss) * I[3];
  const S xz = c * I[5] - s * I[4];
  const S yz = s * I[5] + c * I[4];
  const S zz = I[2];
  // Rx(alpha) (.) Rx(alpha)^T
  const auto ca = j.ca, sa = j.sa, c2 = ca * ca, s2 = sa * sa, csa = ca * sa;
  return {xx,
          c2 * yy - two * csa * yz + s2 * zz,
          s2 * yy + two * csa * yz + c2 * zz,
          ca * xy - sa * xz,
          csa * (yy - zz) + (c2 - s2) * yz,
          sa * xy + ca * xz};
}

// M(q) with motor inertias into M(r, c) (r, c < n), uses s.mc, s.hc, s.Ic.
template <class S, class F, class Mat>
void crba(const F* jf, int n, State<S>& s, Mat& M) {
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const F& j = jf[k];
    const auto& h = vec3(j.h);
    s.mc[k] = j.m, s.hc[k] = {h.x, h.y, h.z};
    s.Ic[k] = {j.Io(0, 0), j.Io(1, 1), j.Io(2, 2), j.Io(0, 1), j.Io(1, 2), j.Io(0, 2)};
  }
  // Fold each composite into its parent: rotate into the parent frame, then move the origin by p:
  // I += (2 p.h + m p.p) 1 - p h' - h p' - m p p'   (h already rotated), h += m p.
  for (int i = n - 1; i >= 1; --i) {
    const auto k = static_cast<size_t>(i);
    const F& j = jf[k];
    const Vec3<S>& p = s.p[k];
    const S mass = s.mc[k], two = constant_like(mass, 2.0);
    const Vec3<S> h = rot(j, s.ct[k], s.st[k], s.hc[k]);
    const Sym3<S> I = congruence(j, s.ct[k], s.st[k], s.Ic[k]);
    const Vec3<S> q =
        add(h, scale(constant_like(mass, 0.5) * mass, p));  // p h' + h p' + m p p' = p q' + q p'
    const S diag = two * dot(p, h) + mass * dot(p, p);
    Sym3<S>& P = s.Ic[k - 1];
    P[0] += I[0] + diag - two * p.x * q.x;
    P[1] += I[1] + diag - two * p.y * q.y;
    P[2] += I[2] + diag - two * p.z * q.z;
    P[3] += I[3] - p.x * q.y - q.x * p.y;
    P[4] += I[4] - p.y * q.z - q.y * p.z;
    P[5] += I[5] - p.x * q.z - q.x * p.z;
    s.mc[k - 1] += mass;
    s.hc[k - 1] = add(s.hc[k - 1], add(h, scale(mass, p)));
  }
  const S zero = constant_like(s.ct[0], 0.0);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const Vec3<S>& h = s.hc[k];
    const Sym3<S>& I = s.Ic[k];
    Vec3<S> nn, f;
    if (jf[k].revolute) {
      nn = {I[5], I[4], I[2]}, f = {-h.y, h.x, zero};  // composite inertia times (z, 0)
      M(i, i) = nn.z + jf[k].jm_link;
    } else {
      nn = {h.y, -h.x, zero}, f = {zero, zero, s.mc[k]};  // times (0, z)
      M(i, i) = f.z + jf[k].jm_link;
    }
    for (int jj = i; jj > 0; --jj) {  // carry that force down to each joint below
      const auto c = static_cast<size_t>(jj);
      const F& jc = jf[c];
      f = rot(jc, s.ct[c], s.st[c], f);
      nn = add(rot(jc, s.ct[c], s.st[c], nn), cross(s.p[c], f));
      const S mij = jf[c - 1].revolute ? nn.z : f.z;
      M(i, jj - 1) = mij, M(jj - 1, i) = mij;
    }
  }
}

}  // namespace blocksim::robot::kernels
