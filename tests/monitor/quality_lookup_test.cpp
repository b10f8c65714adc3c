// A track quality class's look-up on the built-in map: the class's estimate at each cell's own
// operating point, its excess over the steady value taken by speed (so a transition's first metres
// read like nearly straight track at that speed, never like a cell run at 350 km/h), and safe
// speeds ordered ideal >= german-low >= german-high.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "derail/model/physical_constants.hpp"
#include "derail/model/track_input.hpp"
#include "support/builtin_map.hpp"

namespace derail::monitor {
namespace {

TEST(QualityLookup, AtEachCellsOperatingPointTheClassGivesTheCellsEstimateWithin1e9) {
  const CurvingMap& m = test::builtin_curving_map();
  const CurvingMapGrid& g = m.grid();
  int checked = 0;
  for (std::size_t q = 0; q < m.quality_count(); ++q) {
    for (std::size_t i = 1; i < g.curvature_per_m.size(); ++i) {
      for (std::size_t j = 0; j < g.unbalanced_mps2.size(); ++j) {
        const CurvingCell& c = m.cell(i, j);
        const QualityCell& e = m.quality_cell(q, i, j);
        if (c.failed() || e.failed()) continue;
        // Cells sharing their speed with a neighbour of the row take the worst of them: skip those.
        const bool shared = (j > 0 && m.cell(i, j - 1).speed_mps == c.speed_mps) ||
                            (j + 1 < g.unbalanced_mps2.size() && m.cell(i, j + 1).speed_mps == c.speed_mps);
        if (shared) continue;
        const CurvingPrediction p = m.predict(c.speed_mps, g.curvature_per_m[i], c.cant_rad, QualityPick{int(q)});
        ASSERT_FALSE(p.wheel_lift) << q << " " << i << " " << j;
        EXPECT_NEAR(p.dq_max, std::max(e.dq_max, c.dq_max), 1e-9) << q << " " << i << " " << j;
        EXPECT_NEAR(p.unloading_max, std::max(e.unloading_max, c.unloading_max), 1e-9) << q << " " << i << " " << j;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(QualityLookup, ATransitionsFirstMetresReadLikeNearlyStraightTrackNotLikeAFastCell) {
  const CurvingMap& m = test::builtin_curving_map();
  for (TrackQualityCode code : {kQualityGermanLow, kQualityGermanHigh}) {
    const QualityPick pick = m.pick(code);
    const double straight = m.safe_speed_mps(0.0, 0.0, 0.65, 0.6, pick);
    ASSERT_GT(straight, 0.0);
    // The first 1 % of a transition into R 1500 m / 150 mm (curvature and cant ramp together).
    for (const double f : {0.0005, 0.002, 0.01}) {
      const double k = f / 1500.0;
      const double v = m.safe_speed_mps(k, model::cant_angle_rad(f * 0.150, k), 0.65, 0.6, pick);
      // Within 20 km/h: a curve gentler than R 10 000 m takes that row's steady values (conservative),
      // 13 km/h below straight track for german-low; never the 0 of a fast cell's excess.
      EXPECT_NEAR(v, straight, model::kmh_to_mps(20.0)) << builtin_quality_name(code) << " at " << f;
    }
  }
}

TEST(QualityLookup, SafeSpeedsOrderIdealGermanLowGermanHighThroughATransition) {
  const CurvingMap& m = test::builtin_curving_map();
  for (int step = 1; step <= 20; ++step) {
    const double f = step / 20.0;
    const double k = f / 1500.0, phi = model::cant_angle_rad(f * 0.150, k);
    const double ideal = m.safe_speed_mps(k, phi, 0.65, 0.6);
    const double low = m.safe_speed_mps(k, phi, 0.65, 0.6, m.pick(kQualityGermanLow));
    const double high = m.safe_speed_mps(k, phi, 0.65, 0.6, m.pick(kQualityGermanHigh));
    const double unknown = m.safe_speed_mps(k, phi, 0.65, 0.6, m.pick(20));
    EXPECT_GE(ideal, low) << f;
    EXPECT_GE(low, high) << f;
    EXPECT_GT(high, 0.0) << f;
    EXPECT_LE(unknown, high) << f;  // a class not held: the most severe held one, or worse
  }
}

}  // namespace
}  // namespace derail::monitor
