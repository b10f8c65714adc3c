// The driver advisory (DA_SafeSpeedKmh): the lowest of the safe speeds for the geometry under each
// wheelset, through the transition being followed and for the preview, never above the one for
// the track under the train. References: CurvingMap::safe_speed_mps of each geometry on its own,
// and, end to end, the alert frames a monitor sends while it runs at 300 km/h through R 1500 m
// with a straight previewed after the curve.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "derail/can/message_codec.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/monitor/driver_advisory.hpp"
#include "monitor_support.hpp"
#include "support/builtin_map.hpp"

using namespace derail;
using namespace derail::monitor;

namespace {

constexpr double kCurve = 1.0 / 1500.0;
constexpr double kCant_m = 0.150;

// The map's safe speed for a geometry, with the values of `pick` (default: the steady ones).
double safe_kmh(double curvature, double cant_m, QualityPick pick = QualityPick::ideal()) {
  const CurvingMap& map = test::builtin_curving_map();
  const double cant = curvature == 0.0 ? 0.0 : model::cant_angle_rad(cant_m, curvature);
  return model::mps_to_kmh(map.safe_speed_mps(curvature, cant, 0.65, 0.6, pick));
}

model::TrackInput uniform(double curvature, double cant_m) {
  return model::TrackInput::uniform(0.0, curvature, curvature == 0.0 ? 0.0 : model::cant_angle_rad(cant_m, curvature));
}

}  // namespace

TEST(DriverAdvisory, InTheCurveWithAStraightAheadTheCurveUnderTheTrainLimitsIt) {
  DriverAdvisory a(test::builtin_curving_map(), 0.65, 0.6);
  const Advisory& r =
      a.update(uniform(kCurve, kCant_m), {kCurve, kCant_m, kCurve, kCant_m}, true, Geometry{}, QualityPick::ideal());
  EXPECT_EQ(r.safe_speed_kmh, safe_kmh(kCurve, kCant_m));
  EXPECT_EQ(r.source, SafeSpeedSource::under_train);
  EXPECT_LT(r.safe_speed_kmh, 300.0);  // the overspeed run's 300 km/h is not safe in this curve
  EXPECT_EQ(r.ahead_kmh, safe_kmh(0.0, 0.0));
  EXPECT_GT(r.ahead_kmh, r.safe_speed_kmh);
}

TEST(DriverAdvisory, OneWheelsetInTheCurveIsEnough) {
  DriverAdvisory a(test::builtin_curving_map(), 0.65, 0.6);
  model::TrackInput entering = uniform(0.0, 0.0);
  entering.at[0] = uniform(kCurve, kCant_m).at[0];  // only the leading wheelset
  const Advisory& r = a.update(entering, {0.0, 0.0, 0.0, 0.0}, false, Geometry{}, QualityPick::ideal());
  EXPECT_EQ(r.safe_speed_kmh, safe_kmh(kCurve, kCant_m));
  EXPECT_EQ(r.source, SafeSpeedSource::under_train);
}

TEST(DriverAdvisory, TheEndOfTheTransitionCountsFromItsStart) {
  DriverAdvisory a(test::builtin_curving_map(), 0.65, 0.6);
  // The transition into the curve has just begun: every wheelset still on straight track.
  const Advisory& r = a.update(uniform(0.0, 0.0), {0.0, 0.0, kCurve, kCant_m}, false, Geometry{}, QualityPick::ideal());
  EXPECT_EQ(r.safe_speed_kmh, safe_kmh(kCurve, kCant_m));
  EXPECT_EQ(r.source, SafeSpeedSource::transition);
  // Points inside it count too: each of them has its own safe speed, none below the advisory.
  for (double f : {0.25, 0.5, 0.75}) EXPECT_GE(safe_kmh(f * kCurve, f * kCant_m), r.safe_speed_kmh - 1e-9) << f;
}

TEST(DriverAdvisory, APreviewedSharperCurveAheadLimitsItOnTheStraight) {
  DriverAdvisory a(test::builtin_curving_map(), 0.65, 0.6);
  const double sharp = 1.0 / 700.0;
  const Geometry ahead{sharp, model::cant_angle_rad(0.1, sharp)};
  const Advisory& r = a.update(uniform(0.0, 0.0), {0.0, 0.0, 0.0, 0.0}, true, ahead, QualityPick::ideal());
  EXPECT_EQ(r.safe_speed_kmh, safe_kmh(sharp, 0.1));
  EXPECT_EQ(r.source, SafeSpeedSource::ahead);
  // Without the preview the straight under the train governs.
  EXPECT_EQ(a.update(uniform(0.0, 0.0), {0.0, 0.0, 0.0, 0.0}, false, ahead, QualityPick::ideal()).source,
            SafeSpeedSource::under_train);
}

TEST(DriverAdvisory, TiesGoToTheGeometryUnderTheTrain) {
  DriverAdvisory a(test::builtin_curving_map(), 0.65, 0.6);
  const Geometry same{kCurve, model::cant_angle_rad(kCant_m, kCurve)};
  const Advisory& r =
      a.update(uniform(kCurve, kCant_m), {kCurve, kCant_m, kCurve, kCant_m}, true, same, QualityPick::ideal());
  EXPECT_EQ(r.source, SafeSpeedSource::under_train);
}

// The cache of a safe speed holds for its geometry and its class: the same geometry looked up for
// another class gives that class's safe speed at once, and back.
TEST(DriverAdvisory, AnotherClassWithTheSameGeometryChangesTheAdvisory) {
  const CurvingMap& map = test::builtin_curving_map();
  ASSERT_TRUE(map.holds(kQualityGermanLow) && map.holds(kQualityGermanHigh));
  DriverAdvisory a(map, 0.65, 0.6);
  const TransitionGeometry t{kCurve, kCant_m, kCurve, kCant_m};
  const double ideal = a.update(uniform(kCurve, kCant_m), t, false, Geometry{}, QualityPick::ideal()).safe_speed_kmh;
  const double low =
      a.update(uniform(kCurve, kCant_m), t, false, Geometry{}, map.pick(kQualityGermanLow)).safe_speed_kmh;
  const double high =
      a.update(uniform(kCurve, kCant_m), t, false, Geometry{}, map.pick(kQualityGermanHigh)).safe_speed_kmh;
  EXPECT_EQ(ideal, safe_kmh(kCurve, kCant_m));
  EXPECT_EQ(low, safe_kmh(kCurve, kCant_m, map.pick(kQualityGermanLow)));
  EXPECT_EQ(high, safe_kmh(kCurve, kCant_m, map.pick(kQualityGermanHigh)));
  EXPECT_LT(low, ideal);  // irregular track is never safer than ideal track
  EXPECT_LT(high, low);
  EXPECT_EQ(a.update(uniform(kCurve, kCant_m), t, false, Geometry{}, QualityPick::ideal()).safe_speed_kmh, ideal);
  // The envelope (a class the map does not hold) is at most every held class's.
  EXPECT_LE(a.update(uniform(kCurve, kCant_m), t, false, Geometry{}, QualityPick::envelope()).safe_speed_kmh, high);
}

// End to end: a monitor at 300 km/h into R 1500 m / 150 mm (preview: the curve, then once in it
// the straight after it; the curve's geometry at the vehicle from tick 1200, 1000 m, on): every
// DerailmentAlert it sends, with its tick.
namespace {
struct SentAdvisory {
  long tick;
  double kmh;
  SafeSpeedSource source;
};
std::vector<SentAdvisory> advisories_into_the_curve(const char* quality) {
  MonitorSettings s = test::default_settings();
  s.track_quality = quality_name_literal(quality);
  CanMonitor m(s, &test::builtin_curving_map());
  test::InputFeeder in;
  in.preview_distance_m = 1500.0;
  in.preview_curvature_per_m = kCurve;
  in.preview_cant_mm = 150.0;
  TickFrames out;
  can::E2eReceiver rx;
  std::vector<SentAdvisory> sent;
  for (long k = 0; k < 3200; ++k) {  // 16 s: 1333 m
    if (k == 1200) {                 // 1000 m: the curve's geometry at the vehicle, the straight previewed after it
      in.curvature_per_m = kCurve;
      in.cant_mm = 150.0;
      in.preview_distance_m = 2000.0;
      in.preview_curvature_per_m = 0.0;
      in.preview_cant_mm = 0.0;
    }
    in.feed(m, k, test::tick_ns(k));
    m.tick(test::tick_ns(k), out);
    for (int i = 0; i < out.count; ++i) {
      const can::CanFrame& f = out.frame[static_cast<unsigned>(i)];
      if (f.id != static_cast<std::uint32_t>(can::MessageId::derailment_alert)) continue;
      can::DerailmentAlert alert;
      EXPECT_TRUE(can::decode(f, rx, alert).accepted());
      sent.push_back({k, alert.safe_speed_kmh, alert.safe_speed_source});
    }
  }
  return sent;
}
}  // namespace

// On ideal track the geometry alone decides: from the preview to the transition to the curve every
// alert advises the curve's own safe speed (the transition's points are all safer), in the curve
// never the straight ahead, and below 300 km/h.
TEST(DriverAdvisory, TheMonitorNeverAdvisesAboveTheSafeSpeedOfTheCurveItIsIn) {
  const double curve_kmh = safe_kmh(kCurve, kCant_m);
  int alerts_in_curve = 0;
  for (const SentAdvisory& a : advisories_into_the_curve("ideal")) {
    if (a.tick > 10) EXPECT_NEAR(a.kmh, curve_kmh, 0.05 + 1e-9) << "tick " << a.tick;  // the preview, then the curve
    if (a.tick > 1201) {
      ++alerts_in_curve;
      ASSERT_LE(a.kmh, curve_kmh + 0.05) << "tick " << a.tick;
      ASSERT_LT(a.kmh, 300.0);
      ASSERT_NE(a.source, SafeSpeedSource::ahead) << "tick " << a.tick << ": the straight ahead is not the limit";
    }
  }
  EXPECT_GE(alerts_in_curve, 99);  // 10 Hz for 10 s
}

// For the default class (german-low) the same holds for the class's values: in the curve never
// above the curve's safe speed for german-low (below ideal track's), and once every wheelset is
// in it (100 m of transition and 18.2 m of vehicle behind the curve's start: 1.5 s at 300 km/h)
// exactly that speed, the curve under the train limiting it. The curve as the bus carries it:
// TG_CurvaturePerM's 1e-7 1/m make 1/1500 a hair sharper, and the class's safe speed is that
// geometry's.
TEST(DriverAdvisory, ForTheDefaultClassTheMonitorNeverAdvisesAboveTheCurvesSafeSpeedForIt) {
  const CurvingMap& map = test::builtin_curving_map();
  can::E2eReceiver fresh;
  can::TrackGeometry bus;
  ASSERT_TRUE(can::decode(can::encode(can::TrackGeometry{kCurve, 150.0, true, 0}).frame, fresh, bus).accepted());
  const double curve_kmh = safe_kmh(bus.curvature_per_m, kCant_m, map.pick(kDefaultTrackQuality));
  ASSERT_LT(curve_kmh, safe_kmh(kCurve, kCant_m) - 1.0);
  int settled = 0;
  for (const SentAdvisory& a : advisories_into_the_curve("german-low")) {
    if (a.tick <= 1201) continue;
    ASSERT_LE(a.kmh, curve_kmh + 0.05) << "tick " << a.tick;
    if (a.tick > 1200 + 300) {
      ++settled;
      EXPECT_NEAR(a.kmh, curve_kmh, 0.05 + 1e-9) << "tick " << a.tick;
      EXPECT_EQ(a.source, SafeSpeedSource::under_train) << "tick " << a.tick;
    }
  }
  EXPECT_GE(settled, 85);
}

TEST(DriverAdvisory, WithoutAMapTheAdvisoryIsTheCurrentSpeed) {
  CanMonitor m(test::default_settings(), nullptr);
  test::InputFeeder in;
  TickFrames out;
  for (long k = 0; k < 40; ++k) {
    in.feed(m, k, test::tick_ns(k));
    m.tick(test::tick_ns(k), out);
  }
  EXPECT_NEAR(m.report().safe_speed_kmh, 300.0, 1e-9);
  EXPECT_EQ(m.report().safe_speed_source, SafeSpeedSource::current_speed);
}
