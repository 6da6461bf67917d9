#pragma once
// Recursive Newton-Euler over prepared joint frames (joint_frames.hpp), over any scalar S: classical
// accelerations, forces about each joint frame origin.
#include "robot/kernels/joint_frames.hpp"

namespace blocksim::robot::kernels {

// tau[0..n) = the joint torques at velocities qd and accelerations qdd (either may be null: zero). kGravity:
// the base accelerates at -gravity0 (gravity in frame 0); kDrive: motor inertia and friction of the drives.
// Uses s.f and s.nn.
template <bool kGravity, bool kDrive, class S, class F, class G>
void rne(const F* jf, int n, State<S>& s, const Vec3<G>& gravity0, const S* qd, const S* qdd, S* tau) {
  const S zero = constant_like(s.ct[0], 0.0);
  const Vec3<S> z3{zero, zero, zero};
  Vec3<S> w = z3, dw = z3, acc = kGravity ? Vec3<S>{-gravity0.x, -gravity0.y, -gravity0.z} : z3;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const F& j = jf[k];
    const S ct = s.ct[k], st = s.st[k];
    const Vec3<S>& p = s.p[k];
    const S v = qd ? qd[k] : zero, a = qdd ? qdd[k] : zero;
    // Acceleration of this frame's origin, in the previous frame, then everything rotated into this frame.
    const Vec3<S> acc_prev = add(add(acc, cross(dw, p)), cross(w, cross(w, p)));
    acc = rot_t(j, ct, st, acc_prev);
    const Vec3<S> wp = rot_t(j, ct, st, w);
    const Vec3<S> dwp = rot_t(j, ct, st, dw);
    if (j.revolute) {
      w = {wp.x, wp.y, wp.z + v};
      dw = {dwp.x + v * wp.y, dwp.y - v * wp.x, dwp.z + a};  // dwp + wp x (v z) + a z
    } else {
      w = wp, dw = dwp;
      const S two = constant_like(v, 2.0);
      acc = add(acc, Vec3<S>{two * v * w.y, -two * v * w.x, a});  // 2 w x (v z) + a z
    }
    // Newton-Euler of the body about the frame origin: f = m a + dw x h + w x (w x h),
    // n = Io dw + w x (Io w) + h x a.
    const auto& h = vec3(j.h);
    s.f[k] = add(add(scale(j.m, acc), cross(dw, h)), cross(w, cross(w, h)));
    s.nn[k] = add(add(times(j.Io, dw), cross(w, times(j.Io, w))), cross(h, acc));
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    if (i + 1 < n) {
      const F& jc = jf[k + 1];
      const Vec3<S> fc = rot(jc, s.ct[k + 1], s.st[k + 1], s.f[k + 1]);
      s.f[k] = add(s.f[k], fc);
      s.nn[k] = add(s.nn[k], add(rot(jc, s.ct[k + 1], s.st[k + 1], s.nn[k + 1]), cross(s.p[k + 1], fc)));
    }
    const F& j = jf[k];
    S t = j.revolute ? s.nn[k].z : s.f[k].z;
    if constexpr (kDrive) {
      const S v = qd ? qd[k] : zero, a = qdd ? qdd[k] : zero;
      t += j.jm_link * a + j.b_link * v;
      add_coulomb(t, v, j.tc_pos_link, j.tc_neg_link);
    }
    tau[k] = t;
  }
}

}  // namespace blocksim::robot::kernels
