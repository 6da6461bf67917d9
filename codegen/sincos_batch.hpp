#pragma once
// sin and cos of all the joint angles at once, for the generated dynamics (codegen/generator/emit_cpp.cpp
// prints one call at the top of each function). Two things make it cheaper than a std::sin and a std::cos per
// angle, and neither changes a bit of the result:
// - Repeats are looked up: the controller's model and the plant's see the same angles in each solver stage,
//   so the last batch of each size is kept per thread for angles the same to the bit. Only this pure
//   function's own results: a hit gives the bits a miss computes, whatever ran before (no hidden state).
// - Two angles share each pass through the arithmetic (a 128-bit vector: SSE2 on x86-64, which every
//   x86-64 has), with no library call.
//
// Accuracy: Cody-Waite reduction by pi/2 in three parts, then the minimax polynomials of fdlibm's kernels
// (Sun Microsystems, 1993), which are within 1 ulp on [-pi/4, pi/4]; so within a few ulp of std::sin /
// std::cos for |x| <= kSincosBatchRange (tests/codegen/sincos_batch_test.cpp). Larger or non-finite angles
// go to std::sin / std::cos.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace blocksim::codegen {

// Up to here k = round(2x / pi) has at most 17 bits and each part of pi/2 has 33, so k times a part is exact.
inline constexpr double kSincosBatchRange = 65536.0;

namespace sincos_detail {

typedef double Pair __attribute__((vector_size(16)));
typedef std::int64_t PairBits __attribute__((vector_size(16)));

inline PairBits bits(Pair v) {
  PairBits b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline Pair from_bits(PairBits b) {
  Pair v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}
// Both lanes of a constant, written as a vector so that it is loaded whole rather than broadcast before each
// use.
constexpr Pair splat(double v) {
  return Pair{v, v};
}

// sin and cos of two angles with |x| <= kSincosBatchRange.
inline void sincos_pair(Pair x, Pair& s, Pair& c) {
  constexpr Pair kTwoOverPi = splat(6.36619772367581382433e-01);
  constexpr Pair kPio2Hi = splat(1.57079632673412561417e+00);   // the first 33 bits of pi/2
  constexpr Pair kPio2Mid = splat(6.07710050630396597660e-11);  // the next 33
  constexpr Pair kPio2Lo = splat(2.02226624871116645580e-21);   // the rest
  constexpr Pair kRoundingShift =
      splat(6755399441055744.0);  // 1.5 * 2^52: adding it rounds to a whole number
  const Pair shifted = x * kTwoOverPi + kRoundingShift;
  const Pair k = shifted - kRoundingShift;      // round(2x / pi), ties to even
  const PairBits quadrant = bits(shifted) & 3;  // k mod 4: the whole number sits in the low mantissa bits
  const Pair r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;  // x - k pi/2, |r| <= pi/4
  const Pair z = r * r;

  // fdlibm's __kernel_sin: sin r = r + r^3 (S1 + z (S2 + ... + z^4 S6)).
  constexpr Pair S1 = splat(-1.66666666666666324348e-01), S2 = splat(8.33333333332248946124e-03),
                 S3 = splat(-1.98412698298579493134e-04), S4 = splat(2.75573137070700676789e-06),
                 S5 = splat(-2.50507602534068634195e-08), S6 = splat(1.58969099521155010221e-10);
  const Pair sin_r = r + (z * r) * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));

  // fdlibm's __kernel_cos: cos r = 1 - z/2 + z^2 (C1 + ... + z^5 C6), with 1 - z/2 summed so that its low
  // bits are kept.
  constexpr Pair C1 = splat(4.16666666666666019037e-02), C2 = splat(-1.38888888888741095749e-03),
                 C3 = splat(2.48015872894767294178e-05), C4 = splat(-2.75573143513906633035e-07),
                 C5 = splat(2.08757232129817482790e-09), C6 = splat(-1.13596475577881948265e-11);
  constexpr Pair kHalf = splat(0.5), kOne = splat(1.0);
  const Pair zz_poly = z * (z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
  const Pair half_z = kHalf * z;
  const Pair w = kOne - half_z;
  const Pair cos_r = w + (((kOne - w) - half_z) + zz_poly);

  // By quadrant, (sin x, cos x) = (sin r, cos r), (cos r, -sin r), (-sin r, -cos r), (-cos r, sin r).
  const PairBits odd = -(quadrant & 1);  // all ones where k is odd
  const PairBits sin_sign = (quadrant & 2) << 62;
  const PairBits cos_sign = ((quadrant + 1) & 2) << 62;
  const PairBits sb = bits(sin_r), cb = bits(cos_r);
  s = from_bits(((sb & ~odd) | (cb & odd)) ^ sin_sign);
  c = from_bits(((cb & ~odd) | (sb & odd)) ^ cos_sign);
}

template <int N>
struct Batch {
  double x[N], s[N], c[N];
  bool filled;
};

}  // namespace sincos_detail

// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < N.
template <int N>
inline void sincos_batch(const double (&x)[N], double (&s)[N], double (&c)[N]) {
  using sincos_detail::Pair;
  thread_local sincos_detail::Batch<N> last{};  // sound as a thread_local: a pure memo (see the top)
  if (last.filled && std::memcmp(x, last.x, sizeof x) == 0) {
    std::memcpy(s, last.s, sizeof s);
    std::memcpy(c, last.c, sizeof c);
    return;
  }
  for (int i = 0; i < N; i += 2) {
    const int j = i + 1 < N ? i + 1 : i;  // an odd count computes its last angle twice
    if (!(std::abs(x[i]) <= kSincosBatchRange && std::abs(x[j]) <= kSincosBatchRange)) {
      s[i] = std::sin(x[i]), c[i] = std::cos(x[i]), s[j] = std::sin(x[j]), c[j] = std::cos(x[j]);
      continue;
    }
    Pair sv, cv;
    sincos_detail::sincos_pair(Pair{x[i], x[j]}, sv, cv);
    s[i] = sv[0], c[i] = cv[0], s[j] = sv[1], c[j] = cv[1];
  }
  std::memcpy(last.x, x, sizeof x);
  std::memcpy(last.s, s, sizeof s);
  std::memcpy(last.c, c, sizeof c);
  last.filled = true;
}

}  // namespace blocksim::codegen
