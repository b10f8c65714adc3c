#pragma once
// The driver advisory: the highest speed safe for all the track the train is on and about to be
// on (DA_SafeSpeedKmh), and which geometry limits it (DA_SafeSpeedSource). It is the lowest of
//   - the safe speed for the geometry under each wheelset now (the curve the train is in),
//   - the safe speed through the rest of the transition the track follower is going through (from
//     the geometry at the leading wheelset to the transition's end: the end and three points
//     between, since the geometry ramps linearly and the map's values are not linear in it), and
//   - the safe speed for the previewed geometry ahead, when a preview is known,
// each CurvingMap::safe_speed_mps of that geometry (below the caution limits less the map's
// safety margin at every speed up to it). Ties go to the geometry met first (under the train,
// then the transition, then ahead). So while the train is in a curve it cannot pass safely at its
// speed, the advisory is below its speed, whatever lies ahead. Each safe speed is recomputed only
// when its geometry changes (a few map look-ups); no heap, no exceptions.
#include <array>

#include "derail/model/track_input.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/safe_speed_source.hpp"

namespace derail::monitor {

// A geometry in the model's convention: signed curvature (> 0 left-hand), signed cant angle.
struct Geometry {
  double curvature_per_m = 0.0;
  double cant_rad = 0.0;
};

// The rest of the transition being followed: from the geometry at the leading wheelset now to the
// transition's end, linear in curvature and in cant height (TrackFollower).
struct TransitionGeometry {
  double from_curvature_per_m = 0.0;
  double from_cant_m = 0.0;
  double to_curvature_per_m = 0.0;
  double to_cant_m = 0.0;
};

struct Advisory {
  double safe_speed_kmh = 0.0;
  SafeSpeedSource source = SafeSpeedSource::current_speed;
  double under_train_kmh = 0.0;  // the lowest over the wheelsets
  double transition_kmh = 0.0;   // the lowest through the transition
  double ahead_kmh = 0.0;        // the preview's (only when ahead_valid)
  bool ahead_valid = false;
};

class DriverAdvisory {
 public:
  static constexpr int kTransitionPoints = 4;  // at 1/4, 1/2, 3/4 and the end

  // dq_limit, unloading_limit: the caution thresholds (the map subtracts its safety margin).
  DriverAdvisory(const CurvingMap& map, double dq_limit, double unloading_limit);

  // One tick: the model's track input (each wheelset's geometry), the transition, the preview, and
  // the map's values for the track quality class in force.
  const Advisory& update(const model::TrackInput& under_train, const TransitionGeometry& transition, bool preview_valid,
                         const Geometry& preview, QualityPick pick);

  const Advisory& advisory() const { return advisory_; }

 private:
  struct Cached {
    bool valid = false;
    Geometry geometry{};
    QualityPick pick{};
    double kmh = 0.0;
  };
  double safe_kmh(Cached& cache, const Geometry& g, QualityPick pick) const;

  const CurvingMap* map_;
  double dq_limit_;
  double unloading_limit_;
  std::array<Cached, model::kWheelsets> under_{};
  std::array<Cached, kTransitionPoints> transition_{};
  Cached ahead_{};
  Advisory advisory_{};
};

}  // namespace derail::monitor
