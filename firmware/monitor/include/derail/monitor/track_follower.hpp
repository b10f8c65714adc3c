#pragma once
// Where the vehicle is along the track, and the geometry each wheelset sees there.
// The distance travelled is the integral of the speed over ticks. Geometry (curvature and cant)
// arrives for the leading wheelset's position; a change is followed through a linear transition
// of `transition_m` instead of a step (real curves have transition spirals, and a step in the
// model's curvature would excite it as no track does). The trailing wheelsets see the geometry the
// leading one saw where they are now: a short history binned by distance, fixed size, no heap.
// Each wheelset also gets the rates at which its curvature and cant change (speed times their
// slope along the track: the transition's, or the history's between its samples), which the
// model's dampers see.
#include <array>

#include "derail/model/track_input.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::monitor {

struct TrackFollowerConfig {
  double transition_m = 100.0;
};

class TrackFollower {
 public:
  // Offsets of the wheelsets behind the leading one (m, >= 0), from the vehicle's topology.
  TrackFollower(const TrackFollowerConfig& config, const std::array<double, model::kWheelsets>& offsets_behind_m);

  // Advances by speed * dt and takes the latest geometry target (curvature 1/m signed, cant in m
  // with the outer rail raised).
  void advance(double speed_mps, double dt_s, double target_curvature_per_m, double target_cant_m);

  double distance_m() const { return distance_m_; }
  double curvature_per_m() const { return curvature_; }  // at the leading wheelset
  double cant_m() const { return cant_; }
  // The end of the transition being followed (the latest geometry target); once the transition
  // is complete, the geometry at the leading wheelset.
  double target_curvature_per_m() const { return target_curvature_; }
  double target_cant_m() const { return target_cant_; }

  // The model's track input for this tick (speed, curvature and cant angle per wheelset).
  model::TrackInput track_input(double speed_mps) const;

 private:
  struct Sample {
    double distance_m, curvature_per_m, cant_m;
  };
  struct Slope {
    double curvature_per_m2 = 0.0, cant = 0.0;  // d/ds of curvature (1/m per m) and of cant (m per m)
  };
  static constexpr int kHistory = 256;    // samples
  static constexpr double kBin_m = 0.25;  // one sample per this much distance
  Sample at_distance(double s, Slope& slope) const;

  TrackFollowerConfig config_;
  std::array<double, model::kWheelsets> offsets_m_{};
  double distance_m_ = 0.0;
  double curvature_ = 0.0, cant_ = 0.0;  // now, at the leading wheelset
  double target_curvature_ = 0.0, target_cant_ = 0.0;
  double from_curvature_ = 0.0, from_cant_ = 0.0, transition_start_m_ = 0.0;
  Slope slope_{};  // at the leading wheelset: the transition's while in it, else 0
  std::array<Sample, kHistory> history_{};
  int history_count_ = 0;
  int history_head_ = 0;  // index of the newest sample
};

}  // namespace derail::monitor
