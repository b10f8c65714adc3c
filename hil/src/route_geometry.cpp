#include "derail/hil/route_geometry.hpp"

#include <algorithm>

namespace derail::hil {

RouteGeometry::RouteGeometry(const std::vector<RouteSegment>& route) : route_(route) {
  if (route_.empty()) route_.push_back(RouteSegment{.length_m = 1e9});
  double s = 0.0;
  for (std::size_t i = 0; i < route_.size(); ++i) {
    segment_start_m_.push_back(s);
    s += route_[i].length_m;
    if (i + 1 < route_.size())
      boundaries_.push_back({s - route_[i].exit_transition_m, s + route_[i + 1].entry_transition_m});
  }
  end_m_ = s;
}

TrackAt RouteGeometry::at(double distance_m) const {
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    const Boundary& t = boundaries_[b];
    if (distance_m < t.start_m) return {route_[b].curvature_per_m(), route_[b].cant_mm};
    if (distance_m < t.end_m) {
      // Linear ramp (a clothoid in curvature, a straight cant ramp).
      const double u = (distance_m - t.start_m) / (t.end_m - t.start_m);
      const RouteSegment& a = route_[b];
      const RouteSegment& c = route_[b + 1];
      return {a.curvature_per_m() + u * (c.curvature_per_m() - a.curvature_per_m()),
              a.cant_mm + u * (c.cant_mm - a.cant_mm)};
    }
  }
  return {route_.back().curvature_per_m(), route_.back().cant_mm};
}

PreviewAt RouteGeometry::preview(double distance_m) const {
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    if (boundaries_[b].start_m > distance_m) {
      const RouteSegment& next = route_[b + 1];
      return {boundaries_[b].start_m - distance_m, next.curvature_per_m(), next.cant_mm};
    }
  }
  const RouteSegment& last = route_.back();
  return {std::max(0.0, end_m_ - distance_m), last.curvature_per_m(), last.cant_mm};
}

}  // namespace derail::hil
