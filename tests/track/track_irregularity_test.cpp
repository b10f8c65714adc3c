// Track irregularities (model/track_irregularity.hpp), each property against an independent
// reference:
// - variance of each generated process (alignment, vertical, cross level, gauge) = integral of its
//   one-sided PSD over the generated band, by a 2e6-interval trapezoid independent of the
//   generator's frequency grid: within 0.5 %;
// - the PSD estimated from the signal by a plain DFT over one period equals S(W) at four
//   frequencies within 1e-6 (and < 1e-20 S outside the band) (amplitude convention, units, factor 2); a Welch estimate
//   (Hann, 512 m segments, 50 % overlap, 4 seeds, 5 bins) matches S(W) within 20 % at 0.1-1.8 rad/m;
// - same seed -> identical bits; another seed -> another track; mt19937_64 is the standard one;
//   four values of seed 1 pinned (1e-12);
// - rates = finite-difference slope x speed; interpolation exact at grid points; period seamless;
// - measured profiles: validation statuses and indices, interpolation, ideal track outside;
// - the vehicle at 300 km/h over german-low track stays finite and has a dynamic Y/Q.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/track/track_irregularity.hpp"

using namespace derail::model;
using namespace derail::track;

namespace {

constexpr double kB = 0.75;

// The four processes recovered from the rail channels at grid point j.
struct Processes {
  std::vector<double> a, v, c, g;
};

Processes processes_of(const TrackIrregularity& t) {
  Processes p;
  const std::size_t m = t.size();
  p.a.resize(m), p.v.resize(m), p.c.resize(m), p.g.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    const auto& x = t.values_at(j);
    p.a[j] = 0.5 * (x[0] + x[1]);
    p.g[j] = x[0] - x[1];
    p.v[j] = 0.5 * (x[2] + x[3]);
    p.c[j] = (x[2] - x[3]) / (2.0 * kB);
  }
  return p;
}

double variance(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return s / static_cast<double>(x.size());
}

// The spectra written out again here from the published constants (not via spectrum_psd).
double reference_psd(bool high, IrregularityKind kind, double w) {
  const double wc = 0.8246, wr = 0.0206, ws = 0.4380, b = 0.75;
  const double Aa = high ? 6.125e-7 : 2.119e-7;
  const double Av = high ? 1.080e-6 : 4.032e-7;
  const double Ag = high ? 1.032e-7 : 5.32e-8;
  const double d = (w * w + wr * wr) * (w * w + wc * wc);
  switch (kind) {
    case IrregularityKind::alignment: return Aa * wc * wc / d;
    case IrregularityKind::vertical: return Av * wc * wc / d;
    case IrregularityKind::cross_level: return (Av / (b * b)) * wc * wc * w * w / (d * (w * w + ws * ws));
    case IrregularityKind::gauge: return Ag * wc * wc * w * w / (d * (w * w + ws * ws));
  }
  return 0.0;
}

double trapezoid_integral(bool high, IrregularityKind kind, double lo, double hi, int n) {
  const double h = (hi - lo) / n;
  double s = 0.5 * (reference_psd(high, kind, lo) + reference_psd(high, kind, hi));
  for (int i = 1; i < n; ++i) s += reference_psd(high, kind, lo + i * h);
  return s * h;
}

// One-sided PSD estimate at omega from a windowed DFT: G = |sum w x e^{-i W s}|^2 h / (pi sum w^2).
double dft_psd(const double* x, std::size_t n, double h, double omega, bool hann) {
  std::complex<double> acc{0.0, 0.0};
  double w2 = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double w = hann ? 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(j) / static_cast<double>(n)) : 1.0;
    const double arg = omega * h * static_cast<double>(j);
    acc += w * x[j] * std::complex<double>(std::cos(arg), -std::sin(arg));
    w2 += w * w;
  }
  return std::norm(acc) * h / (kPi * w2);
}

const TrackIrregularity& low_track() {
  static const TrackIrregularity t = TrackIrregularity::from_spectrum(Spectrum::german_low, 1).track;
  return t;
}

}  // namespace

TEST(TrackIrregularity, ParsesSpectrumNames) {
  EXPECT_EQ(parse_spectrum("german-low"), Spectrum::german_low);
  EXPECT_EQ(parse_spectrum("german-high"), Spectrum::german_high);
  EXPECT_EQ(parse_spectrum("german-low-interference"), Spectrum::german_low);
  EXPECT_EQ(parse_spectrum("german-high-interference"), Spectrum::german_high);
  EXPECT_FALSE(parse_spectrum("German-Low").has_value());
  EXPECT_FALSE(parse_spectrum("fra-6").has_value());
  EXPECT_FALSE(parse_spectrum("").has_value());
  EXPECT_EQ(spectrum_name(Spectrum::german_low), "german-low");
  EXPECT_EQ(*parse_spectrum(spectrum_name(Spectrum::german_high)), Spectrum::german_high);
}

TEST(TrackIrregularity, PsdMatchesThePublishedFormulas) {
  for (bool high : {false, true}) {
    const Spectrum sp = high ? Spectrum::german_high : Spectrum::german_low;
    for (auto kind : {IrregularityKind::alignment, IrregularityKind::vertical, IrregularityKind::cross_level,
                      IrregularityKind::gauge}) {
      for (double w : {0.01, 0.0524, 0.4380, 0.8246, 2.0, 6.28}) {
        const double ref = reference_psd(high, kind, w);
        EXPECT_NEAR(spectrum_psd(sp, kind, w), ref, 1e-13 * ref) << static_cast<int>(kind) << " " << w;
      }
    }
  }
}

TEST(TrackIrregularity, MersenneTwisterIsTheStandardOne) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ULL);
}

TEST(TrackIrregularity, GridBandAndComponents) {
  const TrackIrregularity& t = low_track();
  ASSERT_FALSE(t.empty());
  EXPECT_TRUE(t.periodic());
  EXPECT_EQ(t.size(), 12000u);
  EXPECT_DOUBLE_EQ(t.length_m(), 3000.0);
  EXPECT_DOUBLE_EQ(t.step_m(), 0.25);
  const double dw = 2.0 * kPi / 3000.0;
  EXPECT_DOUBLE_EQ(t.delta_omega_rad_per_m(), dw);
  // Harmonics 25 (120 m) ... 1000 (3 m).
  EXPECT_EQ(t.components_per_channel(), 1000 - 25 + 1);
  EXPECT_NEAR(t.band_low_rad_per_m(), 24.5 * dw, 1e-15);
  EXPECT_NEAR(t.band_high_rad_per_m(), 1000.5 * dw, 1e-12);
  // A 1 m band on request: harmonics 25 ... 3000.
  SpectrumOptions o;
  o.min_wavelength_m = 1.0;
  const auto wide = TrackIrregularity::from_spectrum(Spectrum::german_low, 1, o);
  ASSERT_TRUE(wide.ok());
  EXPECT_EQ(wide.track.components_per_channel(), 3000 - 25 + 1);
}

TEST(TrackIrregularity, VarianceEqualsIntegralOfPsdOverTheBandWithinHalfAPercent) {
  for (bool high : {false, true}) {
    const auto r = TrackIrregularity::from_spectrum(high ? Spectrum::german_high : Spectrum::german_low, 7);
    ASSERT_TRUE(r.ok());
    const TrackIrregularity& t = r.track;
    const Processes p = processes_of(t);
    const std::array<std::pair<IrregularityKind, const std::vector<double>*>, 4> cases{
        {{IrregularityKind::alignment, &p.a},
         {IrregularityKind::vertical, &p.v},
         {IrregularityKind::cross_level, &p.c},
         {IrregularityKind::gauge, &p.g}}};
    const char* names[] = {"alignment", "vertical", "cross level", "gauge"};
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const double var = variance(*cases[i].second);
      const double integral =
          trapezoid_integral(high, cases[i].first, t.band_low_rad_per_m(), t.band_high_rad_per_m(), 2000000);
      std::printf("%s %-11s RMS %.4g (integral %.4g) rel.err %.2e\n", high ? "high" : "low ", names[i], std::sqrt(var),
                  std::sqrt(integral), var / integral - 1.0);
      EXPECT_NEAR(var / integral, 1.0, 5e-3) << names[i];
    }
  }
}

TEST(TrackIrregularity, FullPeriodDftEqualsPsdAtHarmonics) {
  const TrackIrregularity& t = low_track();
  const Processes p = processes_of(t);
  const double dw = t.delta_omega_rad_per_m();
  for (double w : {0.1, 0.5, 1.0, 2.0}) {
    const double wk = std::round(w / dw) * dw;
    for (auto [kind, x] :
         {std::pair{IrregularityKind::alignment, &p.a}, std::pair{IrregularityKind::gauge, &p.g},
          std::pair{IrregularityKind::vertical, &p.v}, std::pair{IrregularityKind::cross_level, &p.c}}) {
      const double est = dft_psd(x->data(), x->size(), t.step_m(), wk, false);
      const double ref = reference_psd(false, kind, wk);
      EXPECT_NEAR(est / ref, 1.0, 1e-6) << static_cast<int>(kind) << " at " << wk;
    }
  }
  // Outside the band (3-120 m) nothing: 4 rad/m (1.6 m) and 0.03 rad/m (209 m).
  for (double w : {4.0, 0.03}) {
    const double wk = std::round(w / dw) * dw;
    EXPECT_LT(dft_psd(p.a.data(), p.a.size(), t.step_m(), wk, false),
              1e-20 * reference_psd(false, IrregularityKind::alignment, wk))
        << wk;
  }
}

TEST(TrackIrregularity, WelchPsdMatchesSpectrumWithin20Percent) {
  // Averaged periodogram: Hann window, 2048-sample (512 m) segments, 50 % overlap, 4 seeds, and
  // 5 adjacent bins around each frequency, compared with S averaged over the same bins. (With
  // 256 m segments the window's main lobe at 0.1 rad/m reaches below the generated band, 0.051
  // rad/m, and the estimate falls to 0.69 S: leakage into the band that is not generated.)
  const std::size_t seg = 2048;
  const double h = 0.25;
  const double bin = 2.0 * kPi / (static_cast<double>(seg) * h);
  const std::vector<double> centres{0.1, 0.3, 1.0, 1.8};
  std::vector<double> est(centres.size(), 0.0), ref(centres.size(), 0.0);
  int count = 0;
  for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    const auto r = TrackIrregularity::from_spectrum(Spectrum::german_low, seed);
    ASSERT_TRUE(r.ok());
    const Processes p = processes_of(r.track);
    for (std::size_t start = 0; start + seg <= p.a.size(); start += seg / 2) {
      ++count;
      for (std::size_t f = 0; f < centres.size(); ++f) {
        const double kc = std::round(centres[f] / bin);
        for (int d = -2; d <= 2; ++d) est[f] += dft_psd(p.a.data() + start, seg, h, (kc + d) * bin, true);
      }
    }
  }
  for (std::size_t f = 0; f < centres.size(); ++f) {
    const double kc = std::round(centres[f] / bin);
    for (int d = -2; d <= 2; ++d) ref[f] += reference_psd(false, IrregularityKind::alignment, (kc + d) * bin);
    const double ratio = (est[f] / count) / ref[f];
    std::printf("Welch alignment at %.3f rad/m: estimate/S = %.3f (%d segments)\n", kc * bin, ratio, count);
    EXPECT_NEAR(ratio, 1.0, 0.20) << centres[f];
  }
}

TEST(TrackIrregularity, SameSeedSameBitsOtherSeedOtherTrack) {
  const auto a = TrackIrregularity::from_spectrum(Spectrum::german_low, 42);
  const auto b = TrackIrregularity::from_spectrum(Spectrum::german_low, 42);
  const auto c = TrackIrregularity::from_spectrum(Spectrum::german_low, 43);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  ASSERT_EQ(a.track.size(), b.track.size());
  double max_diff = 0.0;
  for (std::size_t j = 0; j < a.track.size(); ++j) {
    EXPECT_EQ(std::memcmp(&a.track.values_at(j), &b.track.values_at(j), sizeof(TrackIrregularity::Values)), 0);
    for (int ch = 0; ch < 4; ++ch)
      max_diff = std::max(max_diff, std::abs(a.track.values_at(j)[ch] - c.track.values_at(j)[ch]));
  }
  EXPECT_GT(max_diff, 1e-3);  // m: tracks of RMS ~2 mm
  // And the high-interference track of the same seed is not the low one scaled by a constant.
  const auto h = TrackIrregularity::from_spectrum(Spectrum::german_high, 42);
  EXPECT_NE(h.track.values_at(100)[0] / a.track.values_at(100)[0],
            h.track.values_at(200)[2] / a.track.values_at(200)[2]);
}

TEST(TrackIrregularity, GeneratorIsPinned) {
  // german-low, seed 1, default options, grid point 1000 (250 m). Pinned to 1e-12 relative, not to
  // the bit: the bits depend on the C library's cos/sin at construction (docs/physics.md, "Bit-reproducible floating
  // point"). A change here means every seed now gives another track: say so in the change log.
  const auto& v = low_track().values_at(1000);
  const std::array<double, 4> pinned{-0.0023162829068250055, -0.0016564376538680749, 0.00027598198057492281,
                                     -0.0015092873262505134};
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(v[c], pinned[c], 1e-12 * std::abs(pinned[c])) << c;
}

TEST(TrackIrregularity, InterpolationIsExactAtGridPointsAndThePeriodIsSeamless) {
  const TrackIrregularity& t = low_track();
  for (std::size_t j : {0u, 1u, 777u, 5000u, 11999u}) {
    const double s = t.distance_at(j);
    const auto smp = t.sample(s);
    const auto wrapped = t.sample(s + t.length_m());
    const auto negative = t.sample(s - 2.0 * t.length_m());
    for (int ch = 0; ch < 4; ++ch) {
      EXPECT_EQ(smp.value_m[ch], t.values_at(j)[ch]);
      EXPECT_EQ(wrapped.value_m[ch], t.values_at(j)[ch]);
      EXPECT_EQ(negative.value_m[ch], t.values_at(j)[ch]);
    }
  }
  // Across the seam the profile is as smooth as anywhere: the step there is of the size of the
  // ordinary grid steps.
  double max_step = 0.0;
  for (std::size_t j = 0; j + 1 < t.size(); ++j)
    max_step = std::max(max_step, std::abs(t.values_at(j + 1)[0] - t.values_at(j)[0]));
  const double seam = std::abs(t.values_at(0)[0] - t.values_at(t.size() - 1)[0]);
  EXPECT_LE(seam, max_step);
  // Linear between grid points.
  const auto mid = t.sample(t.distance_at(100) + 0.3 * t.step_m());
  EXPECT_NEAR(mid.value_m[3], 0.7 * t.values_at(100)[3] + 0.3 * t.values_at(101)[3], 1e-18);
}

TEST(TrackIrregularity, RatesAreFiniteDifferenceSlopeTimesSpeed) {
  const TrackIrregularity& t = low_track();
  const double speed = kmh_to_mps(300.0);
  const double delta = 1e-3;  // m, inside one 0.25 m segment
  for (double s : {12.1, 250.37, 1999.9, 2999.87}) {
    TrackPoint p;
    t.apply(s, speed, p);
    const auto up = t.sample(s + delta), down = t.sample(s - delta);
    const std::array<double, 4> rate{p.rail_lateral_rate_mps[0], p.rail_lateral_rate_mps[1],
                                     p.rail_vertical_rate_mps[0], p.rail_vertical_rate_mps[1]};
    const std::array<double, 4> value{p.rail_lateral_m[0], p.rail_lateral_m[1], p.rail_vertical_m[0],
                                      p.rail_vertical_m[1]};
    for (int ch = 0; ch < 4; ++ch) {
      const double fd = (up.value_m[ch] - down.value_m[ch]) / (2.0 * delta) * speed;
      EXPECT_NEAR(rate[ch], fd, 1e-9 * std::abs(fd) + 1e-12) << s << " " << ch;
      EXPECT_EQ(value[ch], t.sample(s).value_m[ch]);
    }
  }
  // apply() writes only the irregularities.
  TrackPoint p;
  p.curvature_per_m = 1.0 / 6000.0;
  p.cant_rad = 0.01;
  t.apply(10.0, speed, p);
  EXPECT_EQ(p.curvature_per_m, 1.0 / 6000.0);
  EXPECT_EQ(p.cant_rad, 0.01);
}

TEST(TrackIrregularity, LeadInRampsFromZeroWithConsistentRates) {
  TrackIrregularity t = low_track();
  t.set_lead_in(50.0);
  const double speed = 80.0;
  TrackPoint p;
  t.apply(-1.0, speed, p);
  EXPECT_EQ(p.rail_lateral_m[0], 0.0);
  EXPECT_EQ(p.rail_vertical_rate_mps[1], 0.0);
  t.apply(0.0, speed, p);
  EXPECT_EQ(p.rail_lateral_m[0], 0.0);
  EXPECT_EQ(p.rail_lateral_rate_mps[0], 0.0);
  // Inside: value = r(u) x profile, rate = finite-difference slope x speed.
  for (double s : {3.1, 25.05, 49.9}) {
    const double u = s / 50.0;
    t.apply(s, speed, p);
    EXPECT_NEAR(p.rail_vertical_m[0], u * u * (3 - 2 * u) * low_track().sample(s).value_m[2], 1e-18);
    const double fd = (t.sample(s + 1e-4).value_m[2] - t.sample(s - 1e-4).value_m[2]) / 2e-4 * speed;
    EXPECT_NEAR(p.rail_vertical_rate_mps[0], fd, 1e-7 * std::abs(fd) + 1e-12);
  }
  // After it: unchanged, periodic as before.
  for (double s : {50.0, 77.7, 3000.0 + 10.0}) {
    EXPECT_EQ(t.sample(s).value_m[1], low_track().sample(s).value_m[1]);
    EXPECT_EQ(t.sample(s).slope[3], low_track().sample(s).slope[3]);
  }
  t.set_lead_in(0.0);
  EXPECT_EQ(t.sample(10.0).value_m[0], low_track().sample(10.0).value_m[0]);
}

TEST(TrackIrregularity, EmptyWritesZeros) {
  TrackIrregularity none;
  TrackPoint p;
  p.rail_lateral_m = {1.0, 1.0};
  p.rail_vertical_rate_mps = {1.0, 1.0};
  none.apply(5.0, 50.0, p);
  EXPECT_EQ(p.rail_lateral_m[0], 0.0);
  EXPECT_EQ(p.rail_vertical_rate_mps[1], 0.0);
}

TEST(TrackIrregularity, BadSpectrumOptionsAreRejected) {
  auto bad = [](SpectrumOptions o) {
    return TrackIrregularity::from_spectrum(Spectrum::german_low, 1, o).status == IrregularityStatus::bad_options;
  };
  SpectrumOptions o;
  o.step_m = 0.0;
  EXPECT_TRUE(bad(o));
  o = {};
  o.length_m = std::nan("");
  EXPECT_TRUE(bad(o));
  o = {};
  o.min_wavelength_m = 0.4;  // < 2 steps: would alias
  EXPECT_TRUE(bad(o));
  o = {};
  o.max_wavelength_m = 2.0;  // below the minimum
  EXPECT_TRUE(bad(o));
  o = {};
  o.min_wavelength_m = 130.0;
  EXPECT_TRUE(bad(o));
  o = {};
  o.length_m = 100.0;  // shorter than the longest wavelength
  EXPECT_TRUE(bad(o));
  o = {};
  o.length_m = 1e9;
  EXPECT_TRUE(bad(o));
  o = {};
  o.length_m = 600.0;
  EXPECT_FALSE(bad(o));
}

TEST(TrackIrregularity, FromSamplesValidates) {
  const std::vector<double> d{0.0, 0.5, 1.5, 2.0};
  const std::vector<double> z{0.0, 1e-3, -2e-3, 0.0};
  const std::vector<double> nan_at_2{0.0, 0.0, std::nan(""), 0.0};
  const std::vector<double> back{0.0, 0.5, 0.5, 2.0};
  const std::vector<double> short_ch{0.0, 0.0, 0.0};
  {
    auto r = TrackIrregularity::from_samples(d, z, z, z, z);
    EXPECT_TRUE(r.ok());
  }
  {
    auto r = TrackIrregularity::from_samples(back, z, z, z, z);
    EXPECT_EQ(r.status, IrregularityStatus::non_increasing_distance);
    EXPECT_EQ(r.index, 2u);
  }
  {
    auto r = TrackIrregularity::from_samples(d, z, z, nan_at_2, z);
    EXPECT_EQ(r.status, IrregularityStatus::non_finite_value);
    EXPECT_EQ(r.index, 2u);
  }
  {
    std::vector<double> dn = d;
    dn[3] = INFINITY;
    auto r = TrackIrregularity::from_samples(dn, z, z, z, z);
    EXPECT_EQ(r.status, IrregularityStatus::non_finite_value);
    EXPECT_EQ(r.index, 3u);
  }
  {
    auto r = TrackIrregularity::from_samples(d, z, short_ch, z, z);
    EXPECT_EQ(r.status, IrregularityStatus::size_mismatch);
  }
  {
    const std::vector<double> one{0.0};
    auto r = TrackIrregularity::from_samples(one, one, one, one, one);
    EXPECT_EQ(r.status, IrregularityStatus::too_few_points);
  }
  {
    const std::vector<double> none;
    auto r = TrackIrregularity::from_samples(none, none, none, none, none);
    EXPECT_EQ(r.status, IrregularityStatus::too_few_points);
  }
  EXPECT_EQ(status_name(IrregularityStatus::non_increasing_distance), "distance not increasing");
}

TEST(TrackIrregularity, FromSamplesInterpolatesNonUniformGridAndIsIdealOutside) {
  const std::vector<double> d{10.0, 10.5, 11.5, 12.0};
  const std::vector<double> ll{0.0, 1e-3, -2e-3, 0.0};
  const std::vector<double> rl{0.0, 2e-3, 0.0, 0.0};
  const std::vector<double> lv{0.0, 0.0, 4e-3, 0.0};
  const std::vector<double> rv{1e-3, 1e-3, 1e-3, 1e-3};
  auto r = TrackIrregularity::from_samples(d, ll, rl, lv, rv);
  ASSERT_TRUE(r.ok());
  const TrackIrregularity& t = r.track;
  EXPECT_FALSE(t.periodic());
  EXPECT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.length_m(), 2.0);
  TrackPoint p;
  t.apply(11.0, 10.0, p);  // halfway through [10.5, 11.5]
  EXPECT_NEAR(p.rail_lateral_m[0], -0.5e-3, 1e-18);
  EXPECT_NEAR(p.rail_lateral_m[1], 1e-3, 1e-18);
  EXPECT_NEAR(p.rail_vertical_m[0], 2e-3, 1e-18);
  EXPECT_NEAR(p.rail_vertical_m[1], 1e-3, 1e-18);
  EXPECT_NEAR(p.rail_lateral_rate_mps[0], -3e-3 * 10.0, 1e-15);
  EXPECT_NEAR(p.rail_lateral_rate_mps[1], -2e-3 * 10.0, 1e-15);
  EXPECT_NEAR(p.rail_vertical_rate_mps[0], 4e-3 * 10.0, 1e-15);
  EXPECT_EQ(p.rail_vertical_rate_mps[1], 0.0);
  // Grid points exactly, including both ends.
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto s = t.sample(d[i]);
    EXPECT_EQ(s.value_m[0], ll[i]);
    EXPECT_EQ(s.value_m[2], lv[i]);
  }
  // Outside: ideal track, rates zero.
  for (double s : {9.99, 12.01, -1e6, 1e6}) {
    t.apply(s, 10.0, p);
    EXPECT_EQ(p.rail_vertical_m[1], 0.0);
    EXPECT_EQ(p.rail_lateral_rate_mps[0], 0.0);
  }
}

TEST(TrackIrregularity, VehicleAt300KmhOnGermanLowTrackStaysFiniteWithDynamicYQ) {
  VehicleParams params = default_high_speed_vehicle();
  Vehicle v(params);
  TrackIrregularity track = low_track();
  track.set_lead_in(100.0);  // no step at the start
  const double speed = kmh_to_mps(300.0);
  const auto& x = v.dynamics().topology().body_x_m;
  double s = -x[3];  // carbody position along the track: the leading wheelset starts at 0
  const int ticks = static_cast<int>(10.0 / Vehicle::kTick_s);  // 10 s, 833 m
  double sum = 0.0, sum2 = 0.0, max_dq = 0.0, max_q_change = 0.0;
  int n = 0;
  StatusFlags seen = 0;
  for (int k = 0; k < ticks; ++k) {
    TrackInput in = TrackInput::uniform(speed, 0.0, 0.0);
    for (int i = 0; i < kWheelsets; ++i) track.apply(s + x[3 + i], speed, in.at[i]);
    const TickOutput& out = v.step(in);
    seen |= out.status;
    s += speed * Vehicle::kTick_s;
    ASSERT_TRUE(Vehicle::state_is_sane(v.state().q)) << "tick " << k;
    for (const auto& w : out.wheel) {
      ASSERT_TRUE(std::isfinite(w.Y_N) && std::isfinite(w.Q_N) && std::isfinite(w.dq));
      max_q_change = std::max(max_q_change, std::abs(w.Q_N - v.dynamics().static_wheel_load_N()));
    }
    if (k * Vehicle::kTick_s >= 2.0) {  // after the start transient
      const double dq = out.wheel[0].dq;
      sum += dq, sum2 += dq * dq, ++n;
      max_dq = std::max(max_dq, out.dq_max);
    }
  }
  const double mean = sum / n;
  const double rms_dynamic = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  std::printf("300 km/h german-low: wheel 1L Y/Q dynamic RMS %.4f, max Y/Q all wheels %.4f, max |dQ| %.0f N\n",
              rms_dynamic, max_dq, max_q_change);
  EXPECT_EQ(seen & (kStatusModelReset | kStatusInvalidInput | kStatusWheelLift), 0);
  EXPECT_GT(rms_dynamic, 0.005);
  EXPECT_GT(max_q_change, 1000.0);
  EXPECT_LT(max_dq, 1.2);
}
