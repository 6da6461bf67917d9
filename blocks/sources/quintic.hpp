#pragma once
// The quintic of the trajectory blocks (jtraj, mstraj's blends, ctraj's time scaling): the polynomial in
// s in [0, 1] with given value and slope at both ends and zero second derivative there, so that a trajectory
// built from it starts and ends with zero acceleration. Slopes are per unit s (a velocity times the
// duration). These are the coefficients of the Robotics Toolbox's jtraj.
namespace blocksim {

struct QuinticPoint {
  double p = 0;    // value at s
  double dp = 0;   // d/ds
  double ddp = 0;  // d^2/ds^2
};

// p(0) = p0, p'(0) = v0, p(1) = p1, p'(1) = v1, p''(0) = p''(1) = 0.
inline QuinticPoint quintic(double s, double p0, double v0, double p1, double v1) {
  const double d = p1 - p0;
  const double a5 = 6 * d - 3 * (v0 + v1);
  const double a4 = -15 * d + 8 * v0 + 7 * v1;
  const double a3 = 10 * d - 6 * v0 - 4 * v1;
  // p = a5 s^5 + a4 s^4 + a3 s^3 + v0 s + p0, by Horner.
  return {.p = (((a5 * s + a4) * s + a3) * s * s + v0) * s + p0,
          .dp = ((5 * a5 * s + 4 * a4) * s + 3 * a3) * s * s + v0,
          .ddp = ((20 * a5 * s + 12 * a4) * s + 6 * a3) * s};
}

// The rest-to-rest quintic 10 s^3 - 15 s^4 + 6 s^5 from 0 to 1 (Robotics Toolbox: tpoly).
inline QuinticPoint smoothstep(double s) {
  return quintic(s, 0, 0, 1, 0);
}

}  // namespace blocksim
