// The per-tick path of the prediction ahead allocates nothing: PredictionAhead::update(),
// CurvingMap::predict() and CurvingMap::safe_speed_mps(), over changing previews and speeds.
#include <gtest/gtest.h>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/track_input.hpp"
#include "derail/monitor/prediction_ahead.hpp"
#include "support/alloc_guard.hpp"
#include "support/builtin_map.hpp"

namespace derail::monitor {
namespace {

TEST(PredictionNoHeap, UpdatePredictAndSafeSpeedAllocateNothing) {
  const CurvingMap& map = test::builtin_curving_map();
  PredictionAhead pa(map);
  double sink = 0.0;
  test::AllocGuard guard;
  for (int i = 0; i < 2000; ++i) {
    Preview p;
    p.valid = i % 7 != 0;
    p.distance_m = 1500.0;
    const double radius = 100.0 + 10.0 * (i % 150);  // some beyond the map (R < 150 m)
    p.curvature_per_m = (i % 2 == 0 ? 1.0 : -1.0) / radius;
    p.cant_rad = model::cant_angle_rad(0.001 * (i % 160), p.curvature_per_m);
    const double v = 0.1 * (i % 900);
    const PredictionResult& r = pa.update(v, p, 0.5 * i, QualityPick::ideal());
    sink += r.safe_speed_kmh + r.predicted_dq;
    sink += map.predict(v, p.curvature_per_m, p.cant_rad).dq_max;
    sink += map.safe_speed_mps(p.curvature_per_m, p.cant_rad, 0.65, 0.6);
  }
  EXPECT_EQ(guard.allocations(), 0u);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace derail::monitor
