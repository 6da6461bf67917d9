#pragma once
// Cholesky factorization A = L L^T and the solve with it, over any scalar S (double, a dual number) and any
// matrix with A(r, c).
#include <cmath>

namespace blocksim::robot::kernels {

// In place over the lower triangle of A (n x n); false when A is not positive definite (a pivot <= 0 or not
// finite, judged on the value).
template <class Mat>
bool cholesky(Mat& A, int n) {
  using std::sqrt, std::isfinite;
  for (int j = 0; j < n; ++j) {
    auto d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0) || !isfinite(d)) return false;
    d = sqrt(d);
    A(j, j) = d;
    const auto inv = 1.0 / d;
    for (int i = j + 1; i < n; ++i) {
      auto s = A(i, j);
      for (int k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s * inv;
    }
  }
  return true;
}

// x[0..n) := (L L^T)^-1 x for the factor L of cholesky().
template <class Mat, class S>
void cholesky_solve(const Mat& L, S* x, int n) {
  for (int i = 0; i < n; ++i) {
    S s = x[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * x[k];
    x[i] = s / L(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    S s = x[i];
    for (int k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s / L(i, i);
  }
}

}  // namespace blocksim::robot::kernels
