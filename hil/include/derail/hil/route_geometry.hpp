#pragma once
// The design geometry of a scenario's route along the distance: curvature and cant at a place
// (ramping linearly through the transitions between segments) and the preview of the next
// geometry ahead, as the train's track database would send them (TrackGeometry, TrackPreview).
#include <vector>

#include "derail/hil/scenario.hpp"

namespace derail::hil {

struct TrackAt {
  double curvature_per_m = 0.0;
  double cant_mm = 0.0;
};

struct PreviewAt {
  double distance_m = 0.0;  // to the start of the next change of geometry
  double curvature_per_m = 0.0;
  double cant_mm = 0.0;
};

class RouteGeometry {
 public:
  explicit RouteGeometry(const std::vector<RouteSegment>& route);

  // Beyond the end of the route the last segment goes on.
  TrackAt at(double distance_m) const;
  // The next geometry whose transition starts ahead of distance_m; on the last segment that
  // segment itself, at the distance to the route's end (0 beyond it).
  PreviewAt preview(double distance_m) const;

 private:
  struct Boundary {
    double start_m;  // the transition from segment i to i + 1 spans [start_m, end_m]
    double end_m;
  };
  std::vector<RouteSegment> route_;
  std::vector<double> segment_start_m_;
  std::vector<Boundary> boundaries_;  // boundaries_[i]: between route_[i] and route_[i + 1]
  double end_m_ = 0.0;
};

}  // namespace derail::hil
