#pragma once
// Prediction ahead: from the track preview (the next geometry and the distance to it), the Y/Q and
// unloading the vehicle will reach there at its current speed, the time until then, and the highest
// speed that stays below the caution limits. Per tick: a few table look-ups in the CurvingMap
// (bounded, deterministic, no heap); the safe speed is recomputed only when the preview's geometry
// or the track quality class looked up changes (it does not depend on the speed).
#include <limits>

#include "derail/monitor/curving_map.hpp"

namespace derail::monitor {

struct PredictionConfig {
  double caution_dq = 0.65;        // Y/Q caution threshold (flange climb approach)
  double caution_unloading = 0.6;  // unloading caution threshold (FRA limit 0.9)
};

struct Preview {
  bool valid = false;
  double distance_m = 0.0;       // to the start of the next geometry, when the preview was received
  double curvature_per_m = 0.0;  // signed, model convention
  double cant_rad = 0.0;         // signed, model convention
};

struct PredictionResult {
  bool valid = false;
  double predicted_dq = 0.0;
  double predicted_unloading = 0.0;
  bool predicted_wheel_lift = false;  // the map predicts a lift (or the geometry is beyond it)
  double time_to_curve_s = std::numeric_limits<double>::infinity();  // remaining distance / speed; 0 once there
  double distance_to_curve_m = 0.0;
  double safe_speed_kmh = 0.0;
  bool exceeds_caution = false;  // the prediction at the current speed reaches a caution limit
};

class PredictionAhead {
 public:
  explicit PredictionAhead(const CurvingMap& map, const PredictionConfig& config = {});

  // One tick. speed_mps: current speed (its magnitude is used); distance_since_preview_m: distance
  // travelled since the preview was received; pick: the map's values for the track quality class
  // in force (QualityInForce). Invalid preview or non-finite input: invalid result.
  const PredictionResult& update(double speed_mps, const Preview& preview, double distance_since_preview_m,
                                 QualityPick pick);

  const PredictionResult& result() const { return result_; }
  const PredictionConfig& config() const { return config_; }

 private:
  const CurvingMap* map_;
  PredictionConfig config_;
  PredictionResult result_;
  // Cache of the safe speed: the geometry and the class it was computed for.
  bool cached_ = false;
  QualityPick cached_pick_{};
  double cached_curvature_ = 0.0;
  double cached_cant_ = 0.0;
  double cached_safe_kmh_ = 0.0;
};

}  // namespace derail::monitor
