// Prediction ahead: time to the curve, caution raised before a too-fast curve is reached, a safe
// speed that replayed in the model stays below caution, invalid previews.
#include "derail/monitor/prediction_ahead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/tools/curving_map_builder.hpp"
#include "support/builtin_map.hpp"

namespace derail::monitor {
namespace {

using model::kmh_to_mps;

const CurvingMap& shared_map() {
  static const CurvingMap map = [] {
    CurvingMapGrid g;
    g.curvature_per_m = {0.0, 1.0 / 1000, 1.0 / 500};
    g.unbalanced_mps2 = {-0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
    const tools::CurvingMapBuild b = tools::build_curving_map(model::default_high_speed_vehicle(), g, {}, 2);
    EXPECT_TRUE(b.ok()) << b.error;
    return b.ok() ? *b.map : CurvingMap{};
  }();
  return map;
}

Preview curve_ahead(double distance_m, double radius_m, double cant_m) {
  Preview p;
  p.valid = true;
  p.distance_m = distance_m;
  p.curvature_per_m = 1.0 / radius_m;
  p.cant_rad = model::cant_angle_rad(cant_m, p.curvature_per_m);
  return p;
}

TEST(PredictionAhead, TimeToCurve) {
  PredictionAhead pa(shared_map());
  const Preview p = curve_ahead(1000.0, 700.0, 0.1);
  EXPECT_DOUBLE_EQ(pa.update(40.0, p, 200.0, QualityPick::ideal()).time_to_curve_s, 20.0);
  EXPECT_DOUBLE_EQ(pa.result().distance_to_curve_m, 800.0);
  EXPECT_DOUBLE_EQ(pa.update(-40.0, p, 200.0, QualityPick::ideal()).time_to_curve_s, 20.0);  // magnitude of the speed
  EXPECT_TRUE(std::isinf(pa.update(0.0, p, 200.0, QualityPick::ideal()).time_to_curve_s));   // standstill
  EXPECT_TRUE(pa.result().valid);
  EXPECT_EQ(pa.update(40.0, p, 1200.0, QualityPick::ideal()).time_to_curve_s, 0.0);  // already in it
}

TEST(PredictionAhead, InvalidPreviewOrInputGivesInvalid) {
  PredictionAhead pa(shared_map());
  Preview p = curve_ahead(1000.0, 700.0, 0.1);
  p.valid = false;
  EXPECT_FALSE(pa.update(40.0, p, 0.0, QualityPick::ideal()).valid);
  EXPECT_FALSE(pa.result().exceeds_caution);
  p.valid = true;
  p.curvature_per_m = std::nan("");
  EXPECT_FALSE(pa.update(40.0, p, 0.0, QualityPick::ideal()).valid);
  EXPECT_FALSE(pa.update(std::nan(""), curve_ahead(1000.0, 700.0, 0.1), 0.0, QualityPick::ideal()).valid);
  EXPECT_TRUE(pa.update(40.0, curve_ahead(1000.0, 700.0, 0.1), 0.0, QualityPick::ideal()).valid);
}

// An overspeed approach: 180 km/h toward R = 700 m with 100 mm cant, 3 km ahead. Caution is raised
// on the first tick, long before the curve; the safe speed is reported, and the model run through
// the curve at that speed stays below the caution limits.
TEST(PredictionAhead, CautionBeforeTooFastCurveAndSafeSpeedReplayed) {
  const CurvingMap& map = shared_map();
  PredictionAhead pa(map);
  const Preview p = curve_ahead(3000.0, 700.0, 0.1);
  const double v = kmh_to_mps(180.0);
  double travelled = 0.0;
  double first_caution_time_to_curve = -1.0;
  for (int tick = 0; tick < 4000 && travelled < p.distance_m; ++tick) {
    const PredictionResult& r = pa.update(v, p, travelled, QualityPick::ideal());
    ASSERT_TRUE(r.valid);
    if (r.exceeds_caution && first_caution_time_to_curve < 0.0) first_caution_time_to_curve = r.time_to_curve_s;
    travelled += v * model::Vehicle::kTick_s;
  }
  const PredictionResult& r = pa.result();
  std::printf(
      "180 km/h toward R 700 m / 100 mm: predicted Y/Q %.3f unloading %.3f, caution %.1f s ahead, "
      "safe %.1f km/h\n",
      r.predicted_dq, r.predicted_unloading, first_caution_time_to_curve, r.safe_speed_kmh);
  EXPECT_GT(first_caution_time_to_curve, 55.0);  // at the first tick: 3000 m at 50 m/s = 60 s
  ASSERT_GT(r.safe_speed_kmh, 100.0);
  ASSERT_LT(r.safe_speed_kmh, 180.0);

  // At the safe speed: no caution predicted, and the model through the curve stays below caution.
  const double vs = kmh_to_mps(r.safe_speed_kmh);
  EXPECT_FALSE(pa.update(vs, p, 0.0, QualityPick::ideal()).exceeds_caution);
  model::Vehicle veh(model::default_high_speed_vehicle());
  double dq = 0.0, unl = 0.0;
  bool lift = false;
  for (long k = 0; k < 3400; ++k) {  // 5 s transition, maxima from 12 s to 17 s
    const double ramp = k < 1000 ? static_cast<double>(k) / 1000.0 : 1.0;
    const model::TickOutput& out =
        veh.step(model::TrackInput::uniform(vs, ramp * p.curvature_per_m, ramp * p.cant_rad));
    if (k < 2400) continue;
    if (out.dq_max_wheel >= 0) dq = std::fmax(dq, out.dq_max);
    unl = std::fmax(unl, out.unloading_max);
    lift = lift || (out.status & model::kStatusWheelLift) != 0;
  }
  std::printf("replayed at %.1f km/h: Y/Q %.3f unloading %.3f\n", r.safe_speed_kmh, dq, unl);
  EXPECT_FALSE(lift);
  EXPECT_EQ(veh.resets(), 0);
  EXPECT_LT(dq, pa.config().caution_dq);
  EXPECT_LT(unl, pa.config().caution_unloading);
}

TEST(PredictionAhead, CurveWithinLimitsRaisesNoCaution) {
  PredictionAhead pa(shared_map());
  const PredictionResult& r = pa.update(kmh_to_mps(140.0), curve_ahead(2000.0, 1000.0, 0.1), 0.0, QualityPick::ideal());
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.exceeds_caution);
  EXPECT_GT(r.safe_speed_kmh, 140.0);
  EXPECT_LT(r.predicted_dq, 0.65);
}

TEST(PredictionAhead, SafeSpeedFollowsTheNewPreviewAndConfig) {
  PredictionConfig strict;
  strict.caution_unloading = 0.4;
  PredictionAhead loose(shared_map()), tight(shared_map(), strict);
  const Preview a = curve_ahead(2000.0, 1000.0, 0.1), b = curve_ahead(2000.0, 500.0, 0.1);
  const double sa = loose.update(50.0, a, 0.0, QualityPick::ideal()).safe_speed_kmh;
  const double sb = loose.update(50.0, b, 0.0, QualityPick::ideal()).safe_speed_kmh;
  EXPECT_GT(sa, sb);  // the sharper curve is slower
  EXPECT_EQ(loose.update(50.0, a, 10.0, QualityPick::ideal()).safe_speed_kmh, sa);
  EXPECT_LT(tight.update(50.0, a, 0.0, QualityPick::ideal()).safe_speed_kmh, sa);
  // Beyond the map (sharper than its sharpest curve): unsafe, safe speed 0.
  const PredictionResult& r = loose.update(10.0, curve_ahead(500.0, 200.0, 0.0), 0.0, QualityPick::ideal());
  EXPECT_TRUE(r.exceeds_caution);
  EXPECT_TRUE(r.predicted_wheel_lift);
  EXPECT_EQ(r.safe_speed_kmh, 0.0);
}

// The same preview looked up for another track quality class: the prediction and the cached safe
// speed are that class's at once (the built-in map holds german-low and german-high).
TEST(PredictionAhead, AnotherClassWithTheSamePreviewChangesThePredictionAndTheSafeSpeed) {
  const CurvingMap& map = test::builtin_curving_map();
  ASSERT_TRUE(map.holds(kQualityGermanLow) && map.holds(kQualityGermanHigh));
  PredictionAhead pa(map);
  const Preview p = curve_ahead(2000.0, 1500.0, 0.15);
  const double v = kmh_to_mps(200.0);
  for (const QualityPick pick : {map.pick(kQualityGermanLow), map.pick(kQualityGermanHigh), QualityPick::ideal(),
                                 QualityPick::envelope(), map.pick(kQualityGermanLow)}) {
    const PredictionResult& r = pa.update(v, p, 0.0, pick);
    EXPECT_EQ(r.safe_speed_kmh, model::mps_to_kmh(map.safe_speed_mps(p.curvature_per_m, p.cant_rad, 0.65, 0.6, pick)))
        << pick.slot;
    EXPECT_EQ(r.predicted_dq, map.predict(v, p.curvature_per_m, p.cant_rad, pick).dq_max) << pick.slot;
  }
  const double high = pa.update(v, p, 0.0, map.pick(kQualityGermanHigh)).safe_speed_kmh;
  const double ideal = pa.update(v, p, 0.0, QualityPick::ideal()).safe_speed_kmh;
  EXPECT_LT(high, ideal);
}

}  // namespace
}  // namespace derail::monitor
