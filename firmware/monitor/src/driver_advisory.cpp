#include "derail/monitor/driver_advisory.hpp"

#include <algorithm>

#include "derail/model/physical_constants.hpp"

namespace derail::monitor {
namespace {

Geometry of_height(double curvature_per_m, double cant_m) {
  Geometry g;
  g.curvature_per_m = curvature_per_m;
  // As the track follower turns heights into angles (straight and level: exactly 0).
  g.cant_rad = curvature_per_m == 0.0 && cant_m == 0.0 ? 0.0 : model::cant_angle_rad(cant_m, curvature_per_m);
  return g;
}

}  // namespace

DriverAdvisory::DriverAdvisory(const CurvingMap& map, double dq_limit, double unloading_limit)
    : map_(&map), dq_limit_(dq_limit), unloading_limit_(unloading_limit) {}

double DriverAdvisory::safe_kmh(Cached& c, const Geometry& g, QualityPick pick) const {
  if (!c.valid || c.geometry.curvature_per_m != g.curvature_per_m || c.geometry.cant_rad != g.cant_rad ||
      !(c.pick == pick)) {
    c.kmh = model::mps_to_kmh(map_->safe_speed_mps(g.curvature_per_m, g.cant_rad, dq_limit_, unloading_limit_, pick));
    c.geometry = g;
    c.pick = pick;
    c.valid = true;
  }
  return c.kmh;
}

const Advisory& DriverAdvisory::update(const model::TrackInput& under_train, const TransitionGeometry& t,
                                       bool preview_valid, const Geometry& preview, QualityPick pick) {
  Advisory a;
  a.under_train_kmh = model::mps_to_kmh(map_->grid().max_speed_mps);
  for (int i = 0; i < model::kWheelsets; ++i) {
    const auto u = static_cast<unsigned>(i);
    const Geometry g{under_train.at[u].curvature_per_m, under_train.at[u].cant_rad};
    a.under_train_kmh = std::min(a.under_train_kmh, safe_kmh(under_[u], g, pick));
  }
  a.transition_kmh = a.under_train_kmh;
  bool transition_first = true;
  for (int k = 0; k < kTransitionPoints; ++k) {
    const double f = static_cast<double>(k + 1) / kTransitionPoints;
    const Geometry g = of_height(t.from_curvature_per_m + f * (t.to_curvature_per_m - t.from_curvature_per_m),
                                 t.from_cant_m + f * (t.to_cant_m - t.from_cant_m));
    const double v = safe_kmh(transition_[static_cast<unsigned>(k)], g, pick);
    a.transition_kmh = transition_first ? v : std::min(a.transition_kmh, v);
    transition_first = false;
  }
  a.safe_speed_kmh = a.under_train_kmh;
  a.source = SafeSpeedSource::under_train;
  if (a.transition_kmh < a.safe_speed_kmh) {
    a.safe_speed_kmh = a.transition_kmh;
    a.source = SafeSpeedSource::transition;
  }
  a.ahead_valid = preview_valid;
  if (preview_valid) {
    a.ahead_kmh = safe_kmh(ahead_, preview, pick);
    if (a.ahead_kmh < a.safe_speed_kmh) {
      a.safe_speed_kmh = a.ahead_kmh;
      a.source = SafeSpeedSource::ahead;
    }
  }
  advisory_ = a;
  return advisory_;
}

}  // namespace derail::monitor
