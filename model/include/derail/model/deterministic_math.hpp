#pragma once
// Math functions the model evaluates in every tick, written with IEEE 754 basic operations only
// (+ - * /, exact frexp/ldexp scaling), so that with -ffp-contract=off they give the same bits on
// every target. The C libraries do not: glibc's cbrt differs by 1 ulp between x86-64 and aarch64
// (the aarch64 build fuses multiply-adds) and newlib's is another algorithm, which was enough to
// change the 60 s golden hash (tests/cross, scripts/cross-check.sh); newlib's sin, cos and asin
// differ from glibc's by 1 ulp on 0.15-2.4 % of cant angles. Accuracy: cbrt correctly rounded but
// for rare near-halfway cases; sin, cos, asin within 1 ulp, correctly rounded for nearly all
// small angles; atan within 1 ulp everywhere (tests/model/deterministic_math_test.cpp).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace derail::model {

namespace detail {
// a * b = hi + lo exactly (Dekker's product with Veltkamp's split; no fused multiply-add needed,
// valid while |a|, |b| < 2^996, far above the model's range).
struct ExactProduct {
  double hi, lo;
};
inline void veltkamp_split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  hi = c - (c - a);
  lo = a - hi;
}
inline ExactProduct exact_product(double a, double b) {
  double ah, al, bh, bl;
  veltkamp_split(a, ah, al);
  veltkamp_split(b, bh, bl);
  const double p = a * b;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}
}  // namespace detail

// Cube root (0, +-inf and NaN pass through as std::cbrt returns them).
inline double deterministic_cbrt(double x) {
  if (!(x != 0.0) || !std::isfinite(x)) return x + x;  // 0, -0, inf, NaN
  const double a = std::fabs(x);
  int e = 0;
  double m = std::frexp(a, &e);  // a = m 2^e, m in [0.5, 1): exact
  // Fold e mod 3 into m so the exponent divides by 3: m in [0.5, 4), exact.
  int r = e % 3;
  if (r < 0) r += 3;
  m = std::ldexp(m, r);
  const int e3 = (e - r) / 3;
  // Starting value: cbrt on each octave of [0.5, 4) by a quadratic through 3 Chebyshev nodes
  // (relative error < 1e-3), then one Halley step (cubic convergence: < 1e-9).
  double y;
  if (m < 1.0) {
    y = 0.496608 + m * (0.688235 - m * 0.185287);
  } else if (m < 2.0) {
    y = 0.625687 + m * (0.433561 - m * 0.0583617);
  } else {
    y = 0.788317 + m * (0.273126 - m * 0.0183828);
  }
  const double h3 = y * y * y;
  y = y * (h3 + 2.0 * m) / (2.0 * h3 + m);
  // Newton step y - y (y^3 - m) / (3 y^3) with the residual y^3 - m computed (almost) exactly,
  // so the only sizeable rounding is that of the final sum: correctly rounded but for inputs
  // whose root lies within ~1e-26 of a rounding boundary.
  const detail::ExactProduct y2 = detail::exact_product(y, y);
  const detail::ExactProduct y3 = detail::exact_product(y2.hi, y);
  const double residual = (y3.hi - m) + (y3.lo + y2.lo * y);  // y3.hi - m is exact (Sterbenz)
  y = y - y * (residual / (3.0 * y3.hi));
  const double root = std::ldexp(y, e3);
  return x < 0.0 ? -root : root;
}

// Cube root of a positive normal number to about 1e-15 relative (not correctly rounded), cheaper
// than deterministic_cbrt: the profile contact's Hertz size of every patch, every derivative. The
// exponent divided by 3 in the bits (Kahan's starting value, within 4 %), then two Halley steps
// (cubic convergence: 4e-2 -> 1e-5 -> 1e-15). IEEE basic operations only: the same bits on every
// target. 0 and non-positive or non-finite input give 0.
inline double deterministic_cbrt_fast(double x) {
  if (!(x > 0.0) || !(x <= std::numeric_limits<double>::max())) return 0.0;
  if (x < std::numeric_limits<double>::min()) return 0.0;  // subnormal: far below any load here
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3u + 0x2a9f7893782da1ceull;  // 1023 * (2/3) << 52, with Kahan's bias for a good start
  double y = 0.0;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y = y * (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y;
}

// sin and cos on |x| <= pi/4 by their Taylor series (the first omitted term is below 2^-60 of
// the result), the small tail added last so the result is rounded once. The model's angles (cant,
// at most 0.5 rad: Vehicle::step rejects more) are all in range. Beyond it the argument is reduced
// by multiples of pi/2 (Cody and Waite, pi/2 in three parts whose products with k are exact for
// |k| < 2^20): still IEEE basic operations only, so no function of the C library is ever linked;
// |x| >= 2^20 (far beyond any angle here) and infinities give NaN.
inline constexpr double kDeterministicTrigLimit_rad = 0.7853981633974483;  // pi/4

namespace detail {
inline double sin_kernel(double x) {
  if (x == 0.0) return x;  // keeps the sign of -0
  const double z = x * x;
  const double tail =
      z * (-1.0 / 6.0 +
           z * (1.0 / 120.0 +
                z * (-1.0 / 5040.0 +
                     z * (1.0 / 362880.0 +
                          z * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0 +
                                                                                  z * (1.0 / 355687428096000.0))))))));
  return x + x * tail;  // odd: sin_kernel(-x) == -sin_kernel(x)
}

inline double cos_kernel(double x) {
  // 1 - x^2/2 carried exactly (x^2 as an exact product, 1 - h by Fast2Sum), so only the final sum rounds.
  const ExactProduct z = exact_product(x, x);
  const double half_z = 0.5 * z.hi;  // exact
  const double head = 1.0 - half_z;
  const double head_error = (1.0 - head) - half_z;  // exact: 1 - half_z = head + head_error
  const double tail =
      z.hi * z.hi *
      (1.0 / 24.0 +
       z.hi * (-1.0 / 720.0 +
               z.hi * (1.0 / 40320.0 + z.hi * (-1.0 / 3628800.0 + z.hi * (1.0 / 479001600.0 +
                                                                          z.hi * (-1.0 / 87178291200.0 +
                                                                                  z.hi * (1.0 / 20922789888000.0)))))));
  return head + ((tail + head_error) - 0.5 * z.lo);
}

// x = k pi/2 + r with |r| <= about pi/4; k mod 4 as the quadrant. False (NaN) beyond 2^20.
inline bool reduce_half_pi(double x, double& r, int& quadrant) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kHalfPi1 = 1.57079632673412561417e+00;  // the first 33 bits of pi/2
  constexpr double kHalfPi2 = 6.07710050630396597660e-11;  // the next 33
  constexpr double kHalfPi3 = 2.02226624871116645580e-21;  // the rest
  if (!(std::fabs(x) < 1048576.0)) return false;
  const double k = std::floor(x * kTwoOverPi + 0.5);
  r = ((x - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3;
  quadrant = static_cast<int>(static_cast<long long>(k) & 3);
  return true;
}

// sin(x + shift pi/2) beyond the kernels' range: sin (shift 0) and cos (shift 1) share the
// reduction and differ only in which quadrant of the kernels they read.
inline double sin_shifted(double x, int shift) {
  double r = 0.0;
  int q = 0;
  if (!reduce_half_pi(x, r, q)) return std::numeric_limits<double>::quiet_NaN();
  switch ((q + shift) & 3) {
    case 0: return sin_kernel(r);
    case 1: return cos_kernel(r);
    case 2: return -sin_kernel(r);
    default: return -cos_kernel(r);
  }
}
}  // namespace detail

inline double deterministic_sin(double x) {
  if (std::fabs(x) <= kDeterministicTrigLimit_rad) return detail::sin_kernel(x);
  return detail::sin_shifted(x, 0);
}

inline double deterministic_cos(double x) {
  if (std::fabs(x) <= kDeterministicTrigLimit_rad) return detail::cos_kernel(x);
  return detail::sin_shifted(x, 1);
}

// asin on |x| <= 0.5 (cant height over contact spacing is below 0.15) by its Taylor series,
// sum_n c_n x^(2n+1) with c_n = (2n)! / (4^n (n!)^2 (2n+1)), until a term is below 2^-60 of the sum;
// on 0.5 < |x| <= 1 as pi/2 - 2 asin(sqrt((1 - |x|) / 2)) (whose argument is at most 0.5); NaN
// beyond 1.
inline double deterministic_asin(double x) {
  if (!(std::fabs(x) <= 0.5)) {
    const double a = std::fabs(x);
    if (!(a <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
    constexpr double kHalfPiHi = 1.5707963267948966;                  // pi/2 rounded to a double
    constexpr double kHalfPiLo = 6.123233995736766e-17;               // pi/2 - kHalfPiHi
    const double t = deterministic_asin(std::sqrt(0.5 * (1.0 - a)));  // 1 - a is exact for a > 0.5
    const double r = kHalfPiHi - (2.0 * t - kHalfPiLo);
    return x < 0.0 ? -r : r;
  }
  const double z = x * x;
  double power = z;    // x^(2n) for n = 1
  double ratio = 0.5;  // (2n)! / (4^n (n!)^2): 1/2, 3/8, 5/16, ...
  double tail = 0.0;   // sum over n >= 1 of ratio * power / (2n + 1)
  for (int n = 1; n < 60; ++n) {
    const double term = ratio * power / (2.0 * n + 1.0);
    tail += term;
    if (term <= 0x1p-60 * tail) break;
    power *= z;
    ratio *= (2.0 * n + 1.0) / (2.0 * n + 2.0);
  }
  return x + x * tail;
}

// tan on |x| < pi/2 from the sin and cos kernels: directly on |x| <= pi/4, above it as
// 1 / tan(pi/2 - |x|), with pi/2 - |x| carried in two parts (the difference from the high part is
// exact by Sterbenz's lemma). Within 2 ulp on the flange angles (tests/model/
// deterministic_math_test.cpp); beyond pi/2 by reduction as sin and cos. Used for the Nadal limit
// of a configured flange angle.
inline double deterministic_tan(double x) {
  constexpr double kHalfPiHi = 1.5707963267948966;     // pi/2 rounded to a double
  constexpr double kHalfPiLo = 6.123233995736766e-17;  // pi/2 - kHalfPiHi
  const double a = std::fabs(x);
  if (!(a < kHalfPiHi)) {
    double r = 0.0;
    int q = 0;
    if (!detail::reduce_half_pi(x, r, q)) return std::numeric_limits<double>::quiet_NaN();
    const double t = detail::sin_kernel(r) / detail::cos_kernel(r);
    return (q & 1) == 0 ? t : -1.0 / t;
  }
  double t;
  if (a <= kDeterministicTrigLimit_rad) {
    t = detail::sin_kernel(a) / detail::cos_kernel(a);
  } else {
    const double y = (kHalfPiHi - a) + kHalfPiLo;
    t = detail::cos_kernel(y) / detail::sin_kernel(y);
  }
  return x < 0.0 ? -t : t;
}

// atan on the whole real line (the contact angle of a profile slope, tools/profiles). Reduced to
// w = w_hi + w_lo with |w| <= tan(pi/8): atan(x) = pi/2 - atan(1/x) above tan(3 pi/8) and
// pi/4 + atan((x-1)/(x+1)) between, the reduced argument carried as an exact sum (error-free
// products and sums) so the reduction adds no rounding of its own; then the Taylor series
// w - w^3/3 + ... to the 22nd term (the first omitted one is below 2^-58 of w) and the first-order
// term w_lo / (1 + w^2); pi/2 and pi/4 as head + tail, so only the final sums round.
inline double deterministic_atan(double x) {
  if (x != x) return x + x;  // NaN
  if (x == 0.0) return x;    // keeps the sign of -0
  const double a = std::fabs(x);
  constexpr double kPiOver2Head = 1.5707963267948966;     // 0x1.921fb54442d18p+0
  constexpr double kPiOver2Tail = 6.123233995736766e-17;  // pi/2 - head
  constexpr double kPiOver4Head = 0.7853981633974483;
  constexpr double kPiOver4Tail = 3.061616997868383e-17;
  double w_hi, w_lo, head, tail, sign;
  if (a > 2.414213562373095) {  // tan(3 pi/8); 1/a for a = inf is 0: pi/2
    w_hi = 1.0 / a;
    const detail::ExactProduct p = detail::exact_product(a, w_hi);
    w_lo = std::isfinite(a) ? ((1.0 - p.hi) - p.lo) / a : 0.0;  // 1 - p.hi is exact (p.hi ~ 1)
    head = kPiOver2Head;
    tail = kPiOver2Tail;
    sign = -1.0;
  } else if (a > 0.41421356237309503) {  // tan(pi/8)
    // (a - 1) and (a + 1) as exact sums (Knuth's TwoSum), then a corrected quotient.
    const double n_hi = a - 1.0;
    const double n_bb = n_hi - a;
    const double n_lo = (a - (n_hi - n_bb)) + (-1.0 - n_bb);
    const double d_hi = a + 1.0;
    const double d_bb = d_hi - a;
    const double d_lo = (a - (d_hi - d_bb)) + (1.0 - d_bb);
    w_hi = n_hi / d_hi;
    const detail::ExactProduct q = detail::exact_product(w_hi, d_hi);
    w_lo = (((n_hi - q.hi) - q.lo) + (n_lo - w_hi * d_lo)) / d_hi;
    head = kPiOver4Head;
    tail = kPiOver4Tail;
    sign = 1.0;
  } else {
    w_hi = a;
    w_lo = 0.0;
    head = 0.0;
    tail = 0.0;
    sign = 1.0;
  }
  const double z = w_hi * w_hi;
  // p = sum_{n=1..22} (-1)^n z^(n-1) / (2n+1), by Horner from the smallest term.
  constexpr double kCoefficients[22] = {-1.0 / 3.0,  1.0 / 5.0,  -1.0 / 7.0,  1.0 / 9.0,  -1.0 / 11.0, 1.0 / 13.0,
                                        -1.0 / 15.0, 1.0 / 17.0, -1.0 / 19.0, 1.0 / 21.0, -1.0 / 23.0, 1.0 / 25.0,
                                        -1.0 / 27.0, 1.0 / 29.0, -1.0 / 31.0, 1.0 / 33.0, -1.0 / 35.0, 1.0 / 37.0,
                                        -1.0 / 39.0, 1.0 / 41.0, -1.0 / 43.0, 1.0 / 45.0};
  double p = kCoefficients[21];
  for (int n = 20; n >= 0; --n) p = kCoefficients[n] + z * p;
  const double small = w_hi * (z * p) + w_lo / (1.0 + z);  // atan(w_hi + w_lo) - w_hi
  const double r = head + (sign * w_hi + (tail + sign * small));
  return x < 0.0 ? -r : r;
}

}  // namespace derail::model
