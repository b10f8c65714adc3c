#include "derail/monitor/prediction_ahead.hpp"

#include <cmath>

#include "derail/model/physical_constants.hpp"

namespace derail::monitor {

PredictionAhead::PredictionAhead(const CurvingMap& map, const PredictionConfig& config) : map_(&map), config_(config) {}

const PredictionResult& PredictionAhead::update(double speed_mps, const Preview& preview,
                                                double distance_since_preview_m, QualityPick pick) {
  result_ = PredictionResult{};
  if (!preview.valid || !std::isfinite(speed_mps) || !std::isfinite(preview.distance_m) ||
      !std::isfinite(preview.curvature_per_m) || !std::isfinite(preview.cant_rad) ||
      !std::isfinite(distance_since_preview_m)) {
    return result_;
  }
  const double v = std::fabs(speed_mps);
  result_.valid = true;
  const double remaining = std::fmax(0.0, preview.distance_m - distance_since_preview_m);
  result_.distance_to_curve_m = remaining;
  if (remaining == 0.0) {
    result_.time_to_curve_s = 0.0;
  } else if (v > 0.0) {
    result_.time_to_curve_s = remaining / v;
  }  // else standstill: +inf (the default)

  const CurvingPrediction p = map_->predict(v, preview.curvature_per_m, preview.cant_rad, pick);
  result_.predicted_dq = p.dq_max;
  result_.predicted_unloading = p.unloading_max;
  result_.predicted_wheel_lift = p.wheel_lift;
  result_.exceeds_caution =
      p.wheel_lift || p.dq_max >= config_.caution_dq || p.unloading_max >= config_.caution_unloading;

  if (!cached_ || preview.curvature_per_m != cached_curvature_ || preview.cant_rad != cached_cant_ ||
      !(pick == cached_pick_)) {
    cached_safe_kmh_ = model::mps_to_kmh(map_->safe_speed_mps(preview.curvature_per_m, preview.cant_rad,
                                                              config_.caution_dq, config_.caution_unloading, pick));
    cached_pick_ = pick;
    cached_curvature_ = preview.curvature_per_m;
    cached_cant_ = preview.cant_rad;
    cached_ = true;
  }
  result_.safe_speed_kmh = cached_safe_kmh_;
  return result_;
}

}  // namespace derail::monitor
