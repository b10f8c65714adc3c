// deterministic_cbrt / _sin / _cos / _tan / _asin / _atan: the model's math functions written with
// IEEE basic operations only, so every target computes the same bits (tests/cross,
// scripts/cross-check.sh).
// Checked against the C library's extended precision (long double: 64-bit or more mantissa) and
// against committed bit patterns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "derail/model/deterministic_math.hpp"

using derail::model::deterministic_asin;
using derail::model::deterministic_atan;
using derail::model::deterministic_cbrt;
using derail::model::deterministic_cos;
using derail::model::deterministic_sin;
using derail::model::deterministic_tan;

namespace {
std::uint64_t bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

// Error of y against an extended-precision value, in units of y's last place.
double error_ulp(long double exact, double y) {
  const double ulp = std::nextafter(std::fabs(y), std::numeric_limits<double>::infinity()) - std::fabs(y);
  return static_cast<double>(std::fabs(static_cast<long double>(y) - exact) / ulp);
}
}  // namespace

TEST(DeterministicCbrt, WithinHalfUlpPlusOneThousandthOnALogUniformSample) {
  std::mt19937_64 rng(7);  // raw output: the same sample on every target
  double worst_ulp = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double mantissa = 1.0 + static_cast<double>(rng() >> 11) * 0x1p-53;
    const double x = std::ldexp(mantissa, static_cast<int>(rng() % 400) - 200);
    worst_ulp = std::max(worst_ulp, error_ulp(std::cbrt(static_cast<long double>(x)), deterministic_cbrt(x)));
  }
  // Correctly rounded would be 0.5; the last Newton step's own rounding adds ~1e-10 ulp, and the
  // reference itself is only good to 2^-11 ulp.
  EXPECT_LT(worst_ulp, 0.501);
}

TEST(DeterministicCbrt, ExactOnPerfectCubesAndOddInSign) {
  for (int k = 1; k <= 100000; ++k) {
    const double c = static_cast<double>(k) * k * k;  // exact below 2^53
    ASSERT_EQ(deterministic_cbrt(c), static_cast<double>(k)) << "cbrt(" << k << "^3)";
    ASSERT_EQ(deterministic_cbrt(-c), -static_cast<double>(k)) << "cbrt(-" << k << "^3)";
  }
  EXPECT_EQ(deterministic_cbrt(0.125), 0.5);
  // Subnormal input: 2^-1071 = (2^-357)^3. Not against std::cbrt: glibc's is 1 ulp low here
  // (0x1.fffffffffffffp-358), and GCC hides that by folding std::cbrt of a constant exactly.
  EXPECT_EQ(deterministic_cbrt(0x1p-1071), 0x1p-357);
}

TEST(DeterministicCbrt, PassesZerosInfinitiesAndNaNThrough) {
  EXPECT_EQ(bits(deterministic_cbrt(0.0)), bits(0.0));
  EXPECT_EQ(bits(deterministic_cbrt(-0.0)), bits(-0.0));
  EXPECT_EQ(deterministic_cbrt(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
  EXPECT_EQ(deterministic_cbrt(-std::numeric_limits<double>::infinity()), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(deterministic_cbrt(std::numeric_limits<double>::quiet_NaN())));
}

// The same bits on every target: values from x86-64, aarch64 (qemu-aarch64) and the Cortex-M7
// (qemu-system-arm), where glibc's cbrt gave ...dd1 and ...02d on x86-64 but ...dd0 / ...02c on aarch64.
TEST(DeterministicCbrt, CommittedBitPatterns) {
  struct Case {
    double x;
    std::uint64_t root_bits;
  };
  const Case cases[] = {
      {0x1.337d87446abc5p+0, 0x3ff1020535771dd0ull},  // load ratios of the golden run
      {0x1.991aa0a60a14bp-1, 0x3fedb1b556a2702dull}, {0x1.5555555555555p-2, 0x3fe63003fbb4c375ull},
      {0x1.999999999999ap-5, 0x3fd793eace1a3426ull}, {0x1.4p+1, 0x3ff5b7209557b0eeull},
  };
  for (const Case& c : cases) EXPECT_EQ(bits(deterministic_cbrt(c.x)), c.root_bits) << "x = " << c.x;
}

TEST(DeterministicTrig, SinCosWithinOneUlpOverPlusMinusPiOver4AndCorrectlyRoundedNearlyAlways) {
  constexpr int kSamples = 100000;
  double worst_sin_ulp = 0.0, worst_cos_ulp = 0.0;
  int sin_misrounded = 0, cos_misrounded = 0;
  for (int i = 0; i <= kSamples; ++i) {
    const double x =
        -derail::model::kDeterministicTrigLimit_rad + 2.0 * derail::model::kDeterministicTrigLimit_rad * i / kSamples;
    const double es = error_ulp(std::sin(static_cast<long double>(x)), deterministic_sin(x));
    const double ec = error_ulp(std::cos(static_cast<long double>(x)), deterministic_cos(x));
    worst_sin_ulp = std::max(worst_sin_ulp, es);
    worst_cos_ulp = std::max(worst_cos_ulp, ec);
    sin_misrounded += es > 0.501;
    cos_misrounded += ec > 0.501;
  }
  EXPECT_LT(worst_sin_ulp, 0.75);
  EXPECT_LT(worst_cos_ulp, 0.6);
  EXPECT_LT(sin_misrounded, kSamples / 30) << "more than 3.3 % not correctly rounded (2.3 % when written)";
  EXPECT_LT(cos_misrounded, kSamples / 200) << "more than 0.5 % not correctly rounded";
}

TEST(DeterministicTrig, AsinWithinOneUlpOnPlusMinusHalf) {
  double worst_ulp = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const double x = -0.5 + i / 100000.0;
    worst_ulp = std::max(worst_ulp, error_ulp(std::asin(static_cast<long double>(x)), deterministic_asin(x)));
  }
  EXPECT_LT(worst_ulp, 0.75);
}

// Outside the kernels' ranges the functions reduce their arguments themselves (no C library call
// is linked): within 4 ulp of the extended-precision value on |x| < 1000 (sin, cos, and tan away
// from its poles) and within 3 ulp on [-1, 1] (asin). The model never needs them.
TEST(DeterministicTrig, ReducedArgumentsWithinFourUlpAndAsinUpToOneWithinThree) {
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = -1000.0 + 0.01 * i + 1e-7;
    worst = std::max(worst, error_ulp(std::sin(static_cast<long double>(x)), deterministic_sin(x)));
    worst = std::max(worst, error_ulp(std::cos(static_cast<long double>(x)), deterministic_cos(x)));
    if (std::fabs(std::cos(x)) > 1e-3)
      worst = std::max(worst, error_ulp(std::tan(static_cast<long double>(x)), deterministic_tan(x)));
  }
  EXPECT_LT(worst, 4.0);
  double worst_asin = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const double x = -1.0 + i / 50000.0;
    worst_asin = std::max(worst_asin, error_ulp(std::asin(static_cast<long double>(x)), deterministic_asin(x)));
  }
  EXPECT_LT(worst_asin, 3.0);
  EXPECT_EQ(deterministic_asin(1.0), 1.5707963267948966);
}

TEST(DeterministicTrig, OddEvenExactAtZeroAndNaNOutsideTheDomain) {
  for (double x : {1e-300, 1e-8, 0.0667, 0.5, 0.78}) {
    EXPECT_EQ(deterministic_sin(-x), -deterministic_sin(x));
    EXPECT_EQ(deterministic_cos(-x), deterministic_cos(x));
  }
  EXPECT_EQ(bits(deterministic_sin(0.0)), bits(0.0));
  EXPECT_EQ(bits(deterministic_sin(-0.0)), bits(-0.0));
  EXPECT_EQ(deterministic_cos(0.0), 1.0);
  EXPECT_EQ(deterministic_asin(0.0), 0.0);
  EXPECT_TRUE(std::isnan(deterministic_sin(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(deterministic_cos(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(deterministic_asin(1.0000001)));
  EXPECT_TRUE(std::isnan(deterministic_sin(1e7)));  // beyond the reduction's range: NaN, never libm
}

// tan over the flange angles a monitor is configured with (30..89 deg, the Nadal limit) within 2 ulp
// of the extended-precision value, over the whole of (-pi/2, pi/2) within 3 ulp (near pi/2 the
// result is large and the argument's own rounding dominates), odd, and the C library's beyond.
TEST(DeterministicTrig, TanWithinTwoUlpOnFlangeAnglesAndThreeOnOpenMinusHalfPiToHalfPi) {
  double worst_ulp = 0.0;
  for (int i = 1; i < 100000; ++i) {
    const double x = -1.5707963267948966 + 3.1415926535897931 * i / 100000.0;
    worst_ulp = std::max(worst_ulp, error_ulp(std::tan(static_cast<long double>(x)), deterministic_tan(x)));
  }
  EXPECT_LT(worst_ulp, 3.0);
  for (double deg = 30.0; deg <= 89.0; deg += 0.25) {
    const double x = deg * (3.14159265358979323846 / 180.0);
    EXPECT_LT(error_ulp(std::tan(static_cast<long double>(x)), deterministic_tan(x)), 2.0) << deg << " deg";
    EXPECT_EQ(deterministic_tan(-x), -deterministic_tan(x));
  }
  EXPECT_EQ(deterministic_tan(2.0), std::tan(2.0));
  EXPECT_EQ(deterministic_tan(0.0), 0.0);
}

// The golden run's cant: h = 0.1 m over 2 b_c = 1.5 m; asin, then sin and cos of that angle.
TEST(DeterministicTrig, CommittedBitPatternsOfTheGoldenRunCant) {
  const double cant_rad = deterministic_asin(0.1 / 1.5);
  EXPECT_EQ(bits(cant_rad), 0x3fb1144f3b8978d3ull);
  EXPECT_EQ(bits(deterministic_sin(cant_rad)), 0x3fb1111111111111ull);
  EXPECT_EQ(bits(deterministic_cos(cant_rad)), 0x3fefedc678f7baf9ull);
}

// atan (contact angles of profile slopes, tools/profiles): a log-uniform sample over 2^-40 ... 2^40
// of both signs, and a dense one across the reduction boundaries tan(pi/8) and tan(3 pi/8).
TEST(DeterministicAtan, WithinOneUlpOnALogUniformSampleAndAcrossTheReductionBoundaries) {
  std::mt19937_64 rng(11);
  double worst_ulp = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double mantissa = 1.0 + static_cast<double>(rng() >> 11) * 0x1p-53;
    double x = std::ldexp(mantissa, static_cast<int>(rng() % 80) - 40);
    if ((rng() & 1u) != 0) x = -x;
    worst_ulp = std::max(worst_ulp, error_ulp(std::atan(static_cast<long double>(x)), deterministic_atan(x)));
  }
  for (int i = 0; i <= 200000; ++i) {
    const double x = -3.0 + 6.0 * i / 200000.0;
    worst_ulp = std::max(worst_ulp, error_ulp(std::atan(static_cast<long double>(x)), deterministic_atan(x)));
  }
  EXPECT_LT(worst_ulp, 1.0);  // 0.76 when written
}

TEST(DeterministicAtan, OddExactAtZeroOneAndInfinityNaNPasses) {
  for (double x : {1e-300, 1e-8, 0.025, 0.41421356237309503, 1.0, 2.747477419, 2.414213562373095, 1e300}) {
    EXPECT_EQ(deterministic_atan(-x), -deterministic_atan(x)) << x;
  }
  EXPECT_EQ(bits(deterministic_atan(0.0)), bits(0.0));
  EXPECT_EQ(bits(deterministic_atan(-0.0)), bits(-0.0));
  EXPECT_EQ(deterministic_atan(1.0), 0x1.921fb54442d18p-1);  // pi/4 rounded
  EXPECT_EQ(deterministic_atan(std::numeric_limits<double>::infinity()), 0x1.921fb54442d18p+0);
  EXPECT_EQ(deterministic_atan(-std::numeric_limits<double>::infinity()), -0x1.921fb54442d18p+0);
  EXPECT_EQ(deterministic_atan(1e-300), 1e-300);
  EXPECT_TRUE(std::isnan(deterministic_atan(std::numeric_limits<double>::quiet_NaN())));
}

// Regression bit patterns (x86-64, written with -ffp-contract=off): rail inclination 1:40, the
// S1002 tread and flank slopes, and both reduction branches.
TEST(DeterministicAtan, CommittedBitPatterns) {
  struct Case {
    double x;
    std::uint64_t atan_bits;
  };
  const Case cases[] = {
      {0x1.999999999999ap-6, 0x3f99983c34a774d2ull},  // 0.025
      {0x1.13404ea4a8c15p-5, 0x3fa1325ceda5dd49ull},  // 0.0336
      {0x1.5fad570e8d3f2p+1, 0x3ff38c354186b466ull},  // 2.747477419: S1002 flank, 70.0 degrees
      {0x1p-1, 0x3fddac670561bb4full},
      {0x1.0624dd2f1a9fcp-10, 0x3f50624d77516e16ull},
      {0x1.28p+5, 0x3ff8b34e55aadb0bull},  // 37
  };
  for (const Case& c : cases) EXPECT_EQ(bits(deterministic_atan(c.x)), c.atan_bits) << "x = " << c.x;
}
