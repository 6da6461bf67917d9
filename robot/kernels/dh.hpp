#pragma once
// One DH row's link transform A_i(q) (frame i-1 <- frame i), over any scalar S, column-major 4 x 4.
#include <cmath>

#include "robot/kernels/vec3.hpp"

namespace blocksim::robot::kernels {

// The row's constants are of type T (double, or the code generator's folded symbols): length a, cos/sin of
// the twist alpha, the fixed d (revolute) or theta (prismatic), the offset. `standard`: Rz(theta) Tz(d) Tx(a)
// Rx(alpha); else Craig's modified convention, Rx(alpha) Tx(a) Rz(theta) Tz(d). Writes A[0..16), column by
// column.
template <class S, class T>
void dh_transform(bool standard, bool revolute, const T& a, const T& ca, const T& sa, const T& d_row,
                  const T& theta_row, const T& offset, const S& q, S* A) {
  using std::cos, std::sin;
  const S theta = revolute ? q + offset : theta_row;
  const S d = revolute ? d_row : q + offset;
  const S ct = cos(theta), st = sin(theta);
  const S zero = constant_like(q, 0.0), one = constant_like(q, 1.0);
  // One entry a statement, in order: a symbol records the operations in the order they run.
  if (standard) {
    A[0] = ct, A[1] = st, A[2] = zero, A[3] = zero;
    A[4] = -st * ca, A[5] = ct * ca, A[6] = sa, A[7] = zero;
    A[8] = st * sa, A[9] = -ct * sa, A[10] = ca, A[11] = zero;
    A[12] = a * ct, A[13] = a * st, A[14] = d, A[15] = one;
  } else {
    A[0] = ct, A[1] = st * ca, A[2] = st * sa, A[3] = zero;
    A[4] = -st, A[5] = ct * ca, A[6] = ct * sa, A[7] = zero;
    A[8] = zero, A[9] = -sa, A[10] = ca, A[11] = zero;
    A[12] = a, A[13] = -sa * d, A[14] = ca * d, A[15] = one;
  }
}

}  // namespace blocksim::robot::kernels
