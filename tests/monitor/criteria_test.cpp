// Golden test vectors of the derailment criteria (CriteriaEvaluator): synthetic force signals with
// a known answer, fed as the model's force samples (2.5 ms apart) at several speeds. The answers
// are worked out here from the standards' definitions (a block of a given length, a sliding mean
// over 2 m, "sustained over 5 ft", Nadal's formula with libm), not from the evaluator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "derail/model/tick_output.hpp"
#include "derail/monitor/criteria.hpp"

using namespace derail;
using namespace derail::monitor;

namespace {

constexpr double kQ0_N = 50'000.0;                          // static wheel load of the test vehicle: P0 = 100 kN
constexpr double kSample_s = 0.0025;                        // two force samples per 5 ms tick
constexpr double kTrackShiftLimit_kN = 10.0 + 100.0 / 3.0;  // Prud'homme, alpha 1

// Speeds whose sample spacing V x 2.5 ms is 0.05, 0.1, 0.2 and 0.4 m (the last above 360 km/h,
// where one 5 ms tick covers 0.8 m).
const std::vector<double> kSpeeds_kmh{72.0, 144.0, 288.0, 576.0};
double spacing_m(double kmh) { return kmh / 3.6 * kSample_s; }

double nadal(double angle_deg, double mu) {
  const double t = std::tan(angle_deg * M_PI / 180.0);
  return (t - mu) / (1.0 + mu * t);
}

// Every wheel at its static load with no lateral force, unless set.
struct Forces {
  std::array<double, 8> y_N{};
  std::array<double, 8> q_N{kQ0_N, kQ0_N, kQ0_N, kQ0_N, kQ0_N, kQ0_N, kQ0_N, kQ0_N};
  std::array<bool, 8> lifted{};
  Forces& lv(int wheel, double ratio) {
    y_N[static_cast<unsigned>(wheel)] = ratio * q_N[static_cast<unsigned>(wheel)];
    return *this;
  }
  model::ForceSample sample() const {
    model::ForceSample s;
    for (unsigned i = 0; i < 8; ++i) {
      s.wheel[i].Y_N = y_N[i];
      s.wheel[i].Q_N = q_N[i];
      s.wheel[i].lifted = lifted[i];
    }
    for (unsigned a = 0; a < 4; ++a) s.sum_y_N[a] = y_N[2 * a + 1] - y_N[2 * a];
    return s;
  }
};

// Feeds `n` samples of `f` at `kmh`; returns the worst result of the criterion over them.
struct Feed {
  CriteriaEvaluator eval;
  explicit Feed(const CriteriaConfig& c = {}, ContactAngleSource angle = model_contact_angle) : eval(c, kQ0_N, angle) {}
  CriterionResult worst{};
  bool ever_exceeded = false;
  void feed(const Forces& f, int n, double kmh, Criterion c) {
    for (int k = 0; k < n; ++k) {
      const CriterionResult& r = eval.add_sample(f.sample(), spacing_m(kmh), kSample_s)[c];
      if (r.channel >= 0 && (worst.channel < 0 || r.ratio > worst.ratio)) worst = r;
      ever_exceeded = ever_exceeded || r.exceeded;
    }
  }
};

int samples_for(double length_m, double kmh) { return static_cast<int>(std::lround(length_m / spacing_m(kmh))); }

}  // namespace

// EN 14363: a block of Y/Q 1.0 on 0.5 lasting L m gives a 2 m mean of 0.5 + 0.5 L / 2 once the
// window holds it: 1.6 m -> 0.90 (exceeded), 0.8 m -> 0.70 (not), at every speed.
TEST(En14363WheelDq, TwoMetreMeanOfABlockIsItsShareOfTheWindowWithin1e9AtFourSpeeds) {
  for (const double kmh : kSpeeds_kmh) {
    for (const double block_m : {1.6, 0.8}) {
      Feed run;
      Forces base, high;
      base.lv(1, 0.5);
      high.lv(1, 1.0);
      run.feed(base, samples_for(4.0, kmh), kmh, Criterion::en14363_wheel_dq);
      run.feed(high, samples_for(block_m, kmh), kmh, Criterion::en14363_wheel_dq);
      run.feed(base, samples_for(4.0, kmh), kmh, Criterion::en14363_wheel_dq);
      const double expected = 0.5 + 0.5 * block_m / 2.0;
      EXPECT_NEAR(run.worst.value, expected, 1e-9) << kmh << " km/h, block " << block_m << " m";
      EXPECT_EQ(run.worst.channel, 1);
      EXPECT_EQ(run.ever_exceeded, expected >= 0.8) << kmh << " km/h, block " << block_m << " m";
    }
  }
}

// The 0.5 m evaluation spacing above 360 km/h: at 576 km/h a tick covers 0.8 m, a sample 0.4 m. A
// block of Y/Q 1.0 over exactly 2 m (five samples) that ends at a tick's middle sample fills the
// whole window there: 2 m mean 1.0. At every tick's end the window holds at most four of them and
// 0.5 of the base: (4 x 1.0 + 0.5) / 5 = 0.9. The tick's result keeps the 1.0.
TEST(En14363WheelDq, APeakBetweenTickEndsIsKeptAt576KmhWithin1e9) {
  Forces base, high;
  base.lv(0, 0.5);
  high.lv(0, 1.0);
  const double step = 576.0 / 3.6 * 0.005;
  const std::vector<std::array<model::ForceSample, 2>> ticks{
      {base.sample(), base.sample()}, {base.sample(), base.sample()}, {base.sample(), base.sample()},
      {high.sample(), high.sample()}, {high.sample(), high.sample()}, {high.sample(), base.sample()},
      {base.sample(), base.sample()}};
  CriteriaEvaluator by_tick({}, kQ0_N);
  CriteriaEvaluator by_sample({}, kQ0_N);
  double tick_max = 0.0, tick_end_max = 0.0;
  for (const auto& samples : ticks) {
    model::TickOutput tick;
    tick.sample = samples;
    tick_max = std::fmax(tick_max, by_tick.update(tick, step, 0.005)[Criterion::en14363_wheel_dq].value);
    by_sample.add_sample(samples[0], step / 2, 0.0025);
    tick_end_max =
        std::fmax(tick_end_max, by_sample.add_sample(samples[1], step / 2, 0.0025)[Criterion::en14363_wheel_dq].value);
  }
  EXPECT_NEAR(tick_max, 1.0, 1e-9);
  EXPECT_NEAR(tick_end_max, 0.9, 1e-9);
}

// EN 14363 track-shift force: an axle's Sum Y of 30 kN with a block of 60 kN over L m has a 2 m
// mean of 30 + 30 L / 2: 1.2 m -> 48 kN > 43.33 kN (exceeded), 0.8 m -> 42 kN (not); to the right
// (negative) the same magnitude, on the other wheel's flange.
TEST(En14363TrackShift, TwoMetreMeanAgainstPrudhommeWithin1e9AtFourSpeeds) {
  for (const double kmh : kSpeeds_kmh) {
    for (const double block_m : {1.2, 0.8}) {
      for (const double sign : {1.0, -1.0}) {
        Feed run;
        Forces base, high;
        base.y_N[5] = sign > 0 ? 30'000.0 : 0.0;  // axle 3 (index 2): Sum Y = Y_R - Y_L
        base.y_N[4] = sign > 0 ? 0.0 : 30'000.0;
        high.y_N[5] = sign > 0 ? 60'000.0 : 0.0;
        high.y_N[4] = sign > 0 ? 0.0 : 60'000.0;
        run.feed(base, samples_for(4.0, kmh), kmh, Criterion::en14363_track_shift);
        run.feed(high, samples_for(block_m, kmh), kmh, Criterion::en14363_track_shift);
        run.feed(base, samples_for(4.0, kmh), kmh, Criterion::en14363_track_shift);
        const double expected = 30.0 + 30.0 * block_m / 2.0;
        EXPECT_NEAR(run.worst.value, expected, 1e-9) << kmh << " km/h";
        EXPECT_NEAR(run.worst.limit, kTrackShiftLimit_kN, 1e-12);
        EXPECT_EQ(run.worst.channel, 2);
        EXPECT_EQ(run.worst.wheel, sign > 0 ? 5 : 4);
        EXPECT_EQ(run.ever_exceeded, expected >= kTrackShiftLimit_kN) << kmh << " km/h, block " << block_m;
      }
    }
  }
}

TEST(En14363TrackShift, FreightAlphaScalesTheLimitExactly) {
  CriteriaConfig c;
  c.track_shift_alpha = 0.85;
  const CriteriaEvaluator e(c, kQ0_N);
  EXPECT_NEAR(e.track_shift_limit_kN(), 0.85 * kTrackShiftLimit_kN, 1e-12);
}

// Japanese practice: Y/Q 0.9 counts only when sustained for 0.05 s: 20 samples of 2.5 ms are
// exceeded, 19 are not, whatever the speed; the sustained value is the block's 0.9.
TEST(JapaneseDuration, ExceededOnlyWhenSustainedForTheDurationAtThreeSpeeds) {
  for (const double kmh : {72.0, 288.0, 576.0}) {
    for (const int n : {20, 19}) {
      Feed run;
      Forces base, high;
      base.lv(6, 0.3);
      high.lv(6, 0.9);
      run.feed(base, 40, kmh, Criterion::japanese_duration);
      run.feed(high, n, kmh, Criterion::japanese_duration);
      run.feed(base, 40, kmh, Criterion::japanese_duration);
      EXPECT_EQ(run.ever_exceeded, n == 20) << kmh << " km/h, " << n << " samples";
      EXPECT_NEAR(run.worst.value, n == 20 ? 0.9 : 0.3, 1e-12) << kmh << " km/h, " << n << " samples";
      EXPECT_EQ(run.worst.channel, 6);
    }
  }
}

// A duration longer than the window's bins hold one sample each (1 s > 120 x 2.5 ms): samples
// share a bin (its Y/Q the lowest of them). Held 1.1 s it is exceeded, held 0.9 s it is not.
TEST(JapaneseDuration, ALongDurationSharedBinsStillCountOnlyWhatIsSustained) {
  CriteriaConfig c;
  c.duration_s = 1.0;
  for (const int n : {440, 360}) {
    Feed run(c);
    Forces base, high;
    base.lv(6, 0.3);
    high.lv(6, 0.9);
    run.feed(base, 500, 144.0, Criterion::japanese_duration);
    run.feed(high, n, 144.0, Criterion::japanese_duration);
    run.feed(base, 500, 144.0, Criterion::japanese_duration);
    EXPECT_EQ(run.ever_exceeded, n == 440) << n << " samples";
    EXPECT_NEAR(run.worst.value, n == 440 ? 0.9 : 0.3, 1e-12) << n << " samples";
  }
}

// FRA single wheel: L/V 1.0 against Nadal(70 deg, 0.5) = 0.9471 must be sustained over 5 ft
// (1.524 m): a block one sample longer than 5 ft is exceeded, one shorter is not.
TEST(FraWheelLv, NadalLimitSustainedOverFiveFeetAtFourSpeeds) {
  const double limit = nadal(70.0, 0.5);
  EXPECT_NEAR(limit, 0.947, 5e-4);
  for (const double kmh : kSpeeds_kmh) {
    const int n_over = static_cast<int>(std::ceil(1.524 / spacing_m(kmh) - 1e-9));
    for (const int n : {n_over, n_over - 1}) {
      Feed run;
      Forces base, high;
      base.lv(2, 0.4);
      high.lv(2, 1.0);
      run.feed(base, samples_for(3.0, kmh), kmh, Criterion::fra_wheel_lv);
      run.feed(high, n, kmh, Criterion::fra_wheel_lv);
      run.feed(base, samples_for(3.0, kmh), kmh, Criterion::fra_wheel_lv);
      EXPECT_EQ(run.ever_exceeded, n == n_over) << kmh << " km/h, " << n * spacing_m(kmh) << " m";
      EXPECT_NEAR(run.worst.limit, limit, 1e-12);
    }
  }
}

// At walking pace (0.56 mm a sample: 2700 samples in 5 ft) the binned window still covers 5 ft:
// a block 0.1 m longer than 5 ft is sustained, one 0.1 m shorter is not (the bins' slack is
// 2 m / 120 = 17 mm).
TEST(FraWheelLv, AtTwoKmhFiveFeetAreStillCoveredWithin17mm) {
  const double kmh = 2.0;
  for (const double block_m : {1.624, 1.424}) {
    Feed run;
    Forces base, high;
    base.lv(2, 0.4);
    high.lv(2, 1.0);
    run.feed(base, samples_for(3.0, kmh), kmh, Criterion::fra_wheel_lv);
    run.feed(high, samples_for(block_m, kmh), kmh, Criterion::fra_wheel_lv);
    run.feed(base, samples_for(0.5, kmh), kmh, Criterion::fra_wheel_lv);
    EXPECT_EQ(run.ever_exceeded, block_m > 1.524) << block_m << " m";
  }
}

TEST(FraWheelLv, TheConfiguredFlangeAngleSetsTheLimitWithin1e12) {
  CriteriaConfig c;
  c.flange_angle_deg = 60.0;
  Feed run(c);
  Forces f;
  f.lv(0, 0.7);  // above Nadal(60, 0.5) = 0.660, below Nadal(70, 0.5)
  run.feed(f, samples_for(2.0, 144.0), 144.0, Criterion::fra_wheel_lv);
  EXPECT_TRUE(run.ever_exceeded);
  EXPECT_NEAR(run.worst.limit, nadal(60.0, 0.5), 1e-12);
  Feed standard;
  standard.feed(f, samples_for(2.0, 144.0), 144.0, Criterion::fra_wheel_lv);
  EXPECT_FALSE(standard.ever_exceeded);
}

// The hook: with a live contact angle of 60 deg on wheel 1L, its limit becomes Nadal(60, 0.5) and
// Weinstock's becomes Nadal(60, 0.5) + 0.5 for its axle; the other wheels keep 70 deg.
namespace {
bool sixty_degrees_on_1l(const model::WheelOutput& w, double& angle_rad) {
  if (!w.flange_contact) return false;
  angle_rad = 60.0 * M_PI / 180.0;
  return true;
}
}  // namespace

TEST(NadalHook, ALiveContactAngleReplacesTheConfiguredOneForThatWheelWithin1e12) {
  Forces f;
  f.lv(0, 0.7).lv(1, 0.5);
  model::ForceSample s = f.sample();
  s.wheel[0].flange_contact = true;
  CriteriaEvaluator live({}, kQ0_N, sixty_degrees_on_1l);
  CriteriaEvaluator configured({}, kQ0_N);
  CriteriaResult r_live, r_configured;
  for (int k = 0; k < samples_for(2.0, 144.0); ++k) {
    r_live = live.add_sample(s, spacing_m(144.0), kSample_s);
    r_configured = configured.add_sample(s, spacing_m(144.0), kSample_s);
  }
  EXPECT_NEAR(r_live.wheel_nadal_min, nadal(60.0, 0.5), 1e-12);
  EXPECT_TRUE(r_live[Criterion::fra_wheel_lv].exceeded);
  EXPECT_EQ(r_live[Criterion::fra_wheel_lv].channel, 0);
  EXPECT_FALSE(r_configured[Criterion::fra_wheel_lv].exceeded);
  // Weinstock: 0.7 + 0.5 = 1.2 against 1.160 live, 1.447 configured.
  EXPECT_NEAR(r_live.weinstock_limit_min, nadal(60.0, 0.5) + 0.5, 1e-12);
  EXPECT_TRUE(r_live[Criterion::weinstock_axle_sum].exceeded);
  EXPECT_FALSE(r_configured[Criterion::weinstock_axle_sum].exceeded);
  // The model's own hook gives no angle for a wheel that reports none (0 rad): the configured 70 deg.
  double angle = 0.0;
  EXPECT_FALSE(model_contact_angle(s.wheel[0], angle));
}

// The model's hook gives a wheel's live contact angle when that wheel is on its flange (the
// profile contact's flange_contact: 45 degrees or more), and none on the tread or flange root, for
// a lifted wheel, or for a cone's angle.
TEST(NadalHook, ModelHookGivesTheLiveAngleOfAWheelOnItsFlangeOnly) {
  model::WheelOutput w;
  w.Q_N = kQ0_N;
  w.flange_contact = true;
  w.contact_angle_rad = 70.18 * M_PI / 180.0;
  double angle = -1.0;
  EXPECT_TRUE(model_contact_angle(w, angle));
  EXPECT_EQ(angle, w.contact_angle_rad);
  w.contact_angle_rad = 52.0 * M_PI / 180.0;
  EXPECT_TRUE(model_contact_angle(w, angle));
  EXPECT_EQ(angle, w.contact_angle_rad);
  angle = -1.0;
  w.contact_angle_rad = 0.05;  // the conical contact's cone angle with its flange spring in contact
  EXPECT_FALSE(model_contact_angle(w, angle));
  w.flange_contact = false;
  w.contact_angle_rad = 35.0 * M_PI / 180.0;  // the flange root, not yet the flank
  EXPECT_FALSE(model_contact_angle(w, angle));
  w.flange_contact = true;
  w.contact_angle_rad = 70.0 * M_PI / 180.0;
  w.lifted = true;
  EXPECT_FALSE(model_contact_angle(w, angle));
  w.lifted = false;
  w.contact_angle_rad = NAN;
  EXPECT_FALSE(model_contact_angle(w, angle));
  EXPECT_EQ(angle, -1.0);
}

// Through the model's hook (the evaluator's default) the FRA single-wheel limit of a flanging wheel
// and Weinstock's limit of its axle follow the wheel's live angle: with the configured flange angle
// at 80 degrees (so that the other wheels' limits lie above), 60, 65 and 70.18 degrees on 1L give
// Nadal(angle, 0.5) and Nadal(angle, 0.5) + 0.5 within 1e-12; off the flange the configured 80.
TEST(NadalHook, ModelHookMakesTheFraAndWeinstockLimitsFollowTheLiveAngleWithin1e12) {
  CriteriaConfig eighty;
  eighty.flange_angle_deg = 80.0;
  for (const double deg : {60.0, 65.0, 70.18}) {
    Forces f;
    f.lv(0, 0.6).lv(1, 0.2);
    model::ForceSample s = f.sample();
    s.wheel[0].flange_contact = true;
    s.wheel[0].contact_angle_rad = deg * M_PI / 180.0;
    CriteriaEvaluator eval(eighty, kQ0_N);
    const CriteriaResult& r = eval.add_sample(s, spacing_m(144.0), kSample_s);
    EXPECT_NEAR(r.wheel_nadal_min, nadal(deg, 0.5), 1e-12) << deg;
    EXPECT_NEAR(r.weinstock_limit_min, nadal(deg, 0.5) + 0.5, 1e-12) << deg;
  }
  Forces f;
  f.lv(0, 0.6).lv(1, 0.2);
  model::ForceSample s = f.sample();
  s.wheel[0].flange_contact = false;
  s.wheel[0].contact_angle_rad = 35.0 * M_PI / 180.0;
  CriteriaEvaluator eval(eighty, kQ0_N);
  const CriteriaResult& r = eval.add_sample(s, spacing_m(144.0), kSample_s);
  EXPECT_NEAR(r.wheel_nadal_min, nadal(80.0, 0.5), 1e-12);
  EXPECT_NEAR(r.weinstock_limit_min, nadal(80.0, 0.5) + 0.5, 1e-12);
}

// FRA truck side: Sum L / Sum V of one side of a bogie, 0.6 sustained over 5 ft. (20 + 12) / 50 =
// 0.64 is exceeded, (20 + 8) / 50 = 0.56 is not.
TEST(FraTruckSideLv, SideSumRatioSustainedOverFiveFeetAtFourSpeeds) {
  for (const double kmh : kSpeeds_kmh) {
    for (const double y2 : {12'000.0, 8'000.0}) {
      Feed run;
      Forces f;
      f.q_N[5] = f.q_N[7] = 25'000.0;  // right side of the rear bogie (wheels 3R and 4R)
      f.y_N[5] = 20'000.0;
      f.y_N[7] = y2;
      run.feed(f, samples_for(2.0, kmh), kmh, Criterion::fra_truck_side_lv);
      const double expected = (20'000.0 + y2) / 50'000.0;
      EXPECT_NEAR(run.worst.value, expected, 1e-12) << kmh;
      EXPECT_EQ(run.worst.channel, 3);  // bogie 1, right
      EXPECT_EQ(run.worst.wheel, 5);
      EXPECT_EQ(run.ever_exceeded, expected >= 0.6) << kmh;
    }
  }
}

// FRA net axle lateral force: |Sum Y| / P0 >= 0.5 sustained over 5 ft; 52 kN on a 100 kN axle is
// exceeded only once it has lasted 5 ft; 48 kN never.
TEST(FraAxleLateral, NetAxleForceOverStaticLoadSustainedOverFiveFeetAtFourSpeeds) {
  for (const double kmh : kSpeeds_kmh) {
    for (const double sum_y : {52'000.0, 48'000.0}) {
      Feed run;
      Forces f;
      f.y_N[1] = sum_y;  // axle 1, to the left
      const int n_over = static_cast<int>(std::ceil(1.524 / spacing_m(kmh) - 1e-9));
      run.feed(f, n_over - 1, kmh, Criterion::fra_axle_lateral);
      EXPECT_FALSE(run.ever_exceeded) << "not yet 5 ft at " << kmh;
      run.feed(f, 1, kmh, Criterion::fra_axle_lateral);
      EXPECT_EQ(run.ever_exceeded, sum_y >= 50'000.0) << kmh;
      EXPECT_NEAR(run.worst.value, sum_y / 100'000.0, 1e-12);
    }
  }
}

// FRA wheel unloading: Q at 10 % of static sustained over 5 ft. Q = 4 kN (unloading 0.92) and a
// lifted wheel (1.0) are exceeded, Q = 6 kN (0.88) is not.
TEST(FraWheelUnloading, TenPercentOfStaticSustainedOverFiveFeetAtFourSpeeds) {
  for (const double kmh : kSpeeds_kmh) {
    struct Case {
      double q_N;
      bool lifted;
      double unloading;
    };
    for (const Case c : {Case{4'000.0, false, 0.92}, Case{6'000.0, false, 0.88}, Case{0.0, true, 1.0}}) {
      Feed run;
      Forces f;
      f.q_N[3] = c.q_N;
      f.lifted[3] = c.lifted;
      run.feed(f, samples_for(2.0, kmh), kmh, Criterion::fra_wheel_unloading);
      EXPECT_NEAR(run.worst.value, c.unloading, 1e-12) << kmh;
      EXPECT_EQ(run.worst.channel, 3);
      EXPECT_EQ(run.ever_exceeded, c.unloading >= 0.9) << kmh << " Q " << c.q_N;
    }
  }
}

// Weinstock: Sum |L/V| of an axle against Nadal(flanging wheel) + mu = 0.9471 + 0.5 = 1.4471:
// 0.9 + 0.55 = 1.45 is exceeded, 0.9 + 0.5 = 1.40 is not; the flanging wheel is the 0.9 one.
TEST(WeinstockAxleSum, AxleSumAgainstNadalPlusFrictionAtFourSpeeds) {
  const double limit = nadal(70.0, 0.5) + 0.5;
  for (const double kmh : kSpeeds_kmh) {
    for (const double other : {0.55, 0.50}) {
      Feed run;
      Forces f;
      f.lv(3, 0.9).lv(2, -other);  // axle 2: right wheel flanging, the left one pushed outward
      run.feed(f, samples_for(2.0, kmh), kmh, Criterion::weinstock_axle_sum);
      EXPECT_NEAR(run.worst.value, 0.9 + other, 1e-12) << kmh;
      EXPECT_NEAR(run.worst.limit, limit, 1e-12);
      EXPECT_EQ(run.worst.channel, 1);
      EXPECT_EQ(run.worst.wheel, 3);
      EXPECT_EQ(run.ever_exceeded, 0.9 + other >= limit) << kmh;
    }
  }
}

// A lifted wheel has no L/V: the Y/Q criteria leave it out instead of reading a number.
TEST(Criteria, ALiftedWheelIsLeftOutOfTheYqCriteria) {
  Feed run;
  Forces f;
  f.y_N[0] = 30'000.0;
  f.q_N[0] = 0.0;
  f.lifted[0] = true;
  run.feed(f, 100, 144.0, Criterion::en14363_wheel_dq);
  EXPECT_NE(run.worst.channel, 0);
  EXPECT_FALSE(run.ever_exceeded);
}

// At standstill nothing is added to the distance windows: the values hold.
TEST(Criteria, AtStandstillTheDistanceWindowsHold) {
  CriteriaEvaluator e({}, kQ0_N);
  Forces f;
  f.lv(0, 0.6);
  for (int k = 0; k < 100; ++k) e.add_sample(f.sample(), 0.1, kSample_s);
  Forces other;
  other.lv(0, 0.1);
  const CriteriaResult& r = e.add_sample(other.sample(), 0.0, kSample_s);
  EXPECT_NEAR(r[Criterion::en14363_wheel_dq].value, 0.6, 1e-12);
}

TEST(CriteriaConfig, ValidationNamesTheKey) {
  CriteriaConfig c;
  EXPECT_TRUE(validate(c).empty());
  c.track_shift_alpha = 0.0;
  EXPECT_EQ(validate(c).substr(0, 17), "track_shift_alpha");
  c = {};
  c.duration_s = 5.0;
  EXPECT_TRUE(validate(c).empty());
  c.duration_s = 5.01;
  EXPECT_EQ(validate(c).substr(0, 10), "duration_s");
  c = {};
  c.flange_angle_deg = 20.0;  // tan 20 deg = 0.36 < mu 0.5: no positive Nadal limit
  EXPECT_EQ(validate(c).substr(0, 12), "fra_friction");
  c = {};
  c.driver_level = AlertLevel::normal;
  EXPECT_EQ(validate(c).substr(0, 11), "alert_level");
  for (const Criterion x : kCriteria) EXPECT_EQ(criterion_from_string(monitor::to_string(x)), x);
  EXPECT_FALSE(criterion_from_string("track_shift").has_value());
}

TEST(CriteriaConfig, FlangeAngleAndWeinstockFrictionOutOfRangeNameTheKey) {
  CriteriaConfig c;
  for (double deg : {0.0, 90.0, std::numeric_limits<double>::quiet_NaN()}) {
    c.flange_angle_deg = deg;
    EXPECT_EQ(validate(c).substr(0, 16), "flange_angle_deg") << deg;
  }
  c = {};
  c.weinstock_friction = -0.1;
  EXPECT_EQ(validate(c).substr(0, 18), "weinstock_friction");
}
