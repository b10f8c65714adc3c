#include "derail/monitor/track_follower.hpp"

#include <cmath>

namespace derail::monitor {

TrackFollower::TrackFollower(const TrackFollowerConfig& config,
                             const std::array<double, model::kWheelsets>& offsets_behind_m)
    : config_(config), offsets_m_(offsets_behind_m), history_count_(1) {
  history_[0] = {0.0, 0.0, 0.0};
}

void TrackFollower::advance(double speed_mps, double dt_s, double target_curvature_per_m, double target_cant_m) {
  if (target_curvature_per_m != target_curvature_ || target_cant_m != target_cant_) {
    // A new target: the transition starts from where the geometry is now.
    from_curvature_ = curvature_;
    from_cant_ = cant_;
    target_curvature_ = target_curvature_per_m;
    target_cant_ = target_cant_m;
    transition_start_m_ = distance_m_;
  }
  if (speed_mps > 0.0 && std::isfinite(speed_mps)) distance_m_ += speed_mps * dt_s;
  const double along = config_.transition_m > 0.0 ? (distance_m_ - transition_start_m_) / config_.transition_m : 1.0;
  const double f = along >= 1.0 ? 1.0 : (along <= 0.0 ? 0.0 : along);
  curvature_ = from_curvature_ + f * (target_curvature_ - from_curvature_);
  cant_ = from_cant_ + f * (target_cant_ - from_cant_);
  const bool in_transition = config_.transition_m > 0.0 && along > 0.0 && along < 1.0;
  slope_ = in_transition ? Slope{(target_curvature_ - from_curvature_) / config_.transition_m,
                                 (target_cant_ - from_cant_) / config_.transition_m}
                         : Slope{};

  // History: a new sample whenever the leading wheelset has moved a bin further; between samples
  // the geometry is linear (at_distance interpolates, the live values closing the newest bin).
  if (distance_m_ - history_[static_cast<unsigned>(history_head_)].distance_m >= kBin_m) {
    history_head_ = (history_head_ + 1) % kHistory;
    history_[static_cast<unsigned>(history_head_)] = {distance_m_, curvature_, cant_};
    if (history_count_ < kHistory) ++history_count_;
  }
}

TrackFollower::Sample TrackFollower::at_distance(double s, Slope& slope) const {
  slope = Slope{};
  if (s >= distance_m_) {
    slope = slope_;
    return {distance_m_, curvature_, cant_};
  }
  // Walk back from the newest sample; interpolate between the two around s.
  Sample later{distance_m_, curvature_, cant_};
  for (int i = 0; i < history_count_; ++i) {
    const Sample& earlier = history_[static_cast<unsigned>((history_head_ - i + kHistory) % kHistory)];
    if (earlier.distance_m <= s) {
      const double span = later.distance_m - earlier.distance_m;
      const double w = span > 0.0 ? (s - earlier.distance_m) / span : 1.0;
      if (span > 0.0)
        slope = {(later.curvature_per_m - earlier.curvature_per_m) / span, (later.cant_m - earlier.cant_m) / span};
      return {s, earlier.curvature_per_m + w * (later.curvature_per_m - earlier.curvature_per_m),
              earlier.cant_m + w * (later.cant_m - earlier.cant_m)};
    }
    later = earlier;
  }
  return later;  // older than the history: the oldest known geometry (straight at start-up)
}

model::TrackInput TrackFollower::track_input(double speed_mps) const {
  model::TrackInput in;
  in.speed_mps = speed_mps;
  const double v = speed_mps > 0.0 && std::isfinite(speed_mps) ? speed_mps : 0.0;
  for (int i = 0; i < model::kWheelsets; ++i) {
    Slope slope;
    const Sample g = at_distance(distance_m_ - offsets_m_[static_cast<unsigned>(i)], slope);
    model::TrackPoint& p = in.at[static_cast<unsigned>(i)];
    p.curvature_per_m = g.curvature_per_m;
    p.cant_rad = g.curvature_per_m == 0.0 && g.cant_m == 0.0 ? 0.0 : model::cant_angle_rad(g.cant_m, g.curvature_per_m);
    // d/dt of sign(kappa) asin(h / 2b) = sign(kappa) h' / (2b cos c), h' = V dh/ds.
    const double cos_c =
        std::sqrt(1.0 - (g.cant_m / model::kStandardContactSpacing_m) * (g.cant_m / model::kStandardContactSpacing_m));
    p.curvature_rate_per_m_s = v * slope.curvature_per_m2;
    p.cant_rate_radps = slope.cant == 0.0 || !(cos_c > 0.0) ? 0.0
                                                            : (g.curvature_per_m < 0.0 ? -1.0 : 1.0) * v * slope.cant /
                                                                  (model::kStandardContactSpacing_m * cos_c);
  }
  return in;
}

}  // namespace derail::monitor
