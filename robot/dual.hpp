#pragma once
// Forward-mode dual numbers: a value and its gradient with respect to N seeded variables, propagated exactly
// (to rounding) through every operation. The dynamics kernels (robot/kernels/) run on them for the exact
// Jacobians of robot/dynamics_jacobian.hpp. Comparisons look at the value only, so a branch (a Coulomb
// friction level, a pivot test) takes the way the value takes, and the derivative is that branch's.
#include <array>
#include <cmath>

namespace blocksim::robot {

template <int N>
struct Dual {
  double v = 0;               // value
  std::array<double, N> d{};  // d v / d x_i

  Dual() = default;
  Dual(double value) : v(value) {}  // a constant (implicit, as the kernels mix constants in)
  // The i-th variable at `value`.
  static Dual variable(double value, int i) {
    Dual x(value);
    x.d[static_cast<size_t>(i)] = 1;
    return x;
  }

  Dual& operator+=(const Dual& y) {
    v += y.v;
    for (int i = 0; i < N; ++i) d[i] += y.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& y) {
    v -= y.v;
    for (int i = 0; i < N; ++i) d[i] -= y.d[i];
    return *this;
  }
  Dual& operator+=(double y) {
    v += y;
    return *this;
  }
  Dual& operator-=(double y) {
    v -= y;
    return *this;
  }
};

// a x + b y: the gradient of any binary operation is one of these.
template <int N>
Dual<N> linear(double value, double a, const Dual<N>& x, double b, const Dual<N>& y) {
  Dual<N> r(value);
  for (int i = 0; i < N; ++i) r.d[i] = a * x.d[i] + b * y.d[i];
  return r;
}
template <int N>
Dual<N> scaled(double value, double a, const Dual<N>& x) {
  Dual<N> r(value);
  for (int i = 0; i < N; ++i) r.d[i] = a * x.d[i];
  return r;
}

template <int N>
Dual<N> operator+(Dual<N> x, const Dual<N>& y) {
  return x += y;
}
template <int N>
Dual<N> operator-(Dual<N> x, const Dual<N>& y) {
  return x -= y;
}
template <int N>
Dual<N> operator*(const Dual<N>& x, const Dual<N>& y) {
  return linear(x.v * y.v, y.v, x, x.v, y);
}
template <int N>
Dual<N> operator/(const Dual<N>& x, const Dual<N>& y) {
  const double r = x.v / y.v;
  return linear(r, 1 / y.v, x, -r / y.v, y);
}
template <int N>
Dual<N> operator-(const Dual<N>& x) {
  return scaled(-x.v, -1.0, x);
}

template <int N>
Dual<N> operator+(Dual<N> x, double y) {
  return x += y;
}
template <int N>
Dual<N> operator+(double x, Dual<N> y) {
  return y += x;
}
template <int N>
Dual<N> operator-(Dual<N> x, double y) {
  return x -= y;
}
template <int N>
Dual<N> operator-(double x, const Dual<N>& y) {
  return scaled(x - y.v, -1.0, y);
}
template <int N>
Dual<N> operator*(const Dual<N>& x, double y) {
  return scaled(x.v * y, y, x);
}
template <int N>
Dual<N> operator*(double x, const Dual<N>& y) {
  return scaled(x * y.v, x, y);
}
template <int N>
Dual<N> operator/(const Dual<N>& x, double y) {
  return scaled(x.v / y, 1 / y, x);
}
template <int N>
Dual<N> operator/(double x, const Dual<N>& y) {
  const double r = x / y.v;
  return scaled(r, -r / y.v, y);
}

template <int N>
Dual<N> cos(const Dual<N>& x) {
  return scaled(std::cos(x.v), -std::sin(x.v), x);
}
template <int N>
Dual<N> sin(const Dual<N>& x) {
  return scaled(std::sin(x.v), std::cos(x.v), x);
}
template <int N>
Dual<N> sqrt(const Dual<N>& x) {
  const double r = std::sqrt(x.v);
  return scaled(r, 0.5 / r, x);
}
template <int N>
bool isfinite(const Dual<N>& x) {
  return std::isfinite(x.v);
}

template <int N>
bool operator<(const Dual<N>& x, const Dual<N>& y) {
  return x.v < y.v;
}
template <int N>
bool operator>(const Dual<N>& x, const Dual<N>& y) {
  return x.v > y.v;
}
template <int N>
bool operator<(const Dual<N>& x, double y) {
  return x.v < y;
}
template <int N>
bool operator>(const Dual<N>& x, double y) {
  return x.v > y;
}
template <int N>
bool operator<=(const Dual<N>& x, double y) {
  return x.v <= y;
}
template <int N>
bool operator>=(const Dual<N>& x, double y) {
  return x.v >= y;
}

// What the dynamics kernels ask of a scalar beyond arithmetic (robot/kernels/vec3.hpp has them for double).
template <int N>
Dual<N> constant_like(const Dual<N>& /*like*/, double v) {
  return Dual<N>(v);
}
template <int N>
void add_coulomb(Dual<N>& t, const Dual<N>& v, double pos, double neg) {
  if (v > 0) t += pos;
  if (v < 0) t += neg;
}

}  // namespace blocksim::robot
