#pragma once
// The latest valid inputs and their age. Speed older than speed_stale_s or geometry older than
// geometry_stale_s is stale; the monitor keeps running the model on the last valid values, with
// the stale flags set and the alert at least caution ("inputs lost"). Once the speed has been
// stale for longer than untrusted_after_s, the vehicle's position along the track (integrated from
// speed) and so the model's state can no longer be trusted: `untrusted` is set (the monitor then
// raises at least a warning). A frame with its valid bit clear refreshes nothing.
#include <cstdint>
#include <limits>

#include "derail/monitor/input_sample.hpp"

namespace derail::monitor {

struct InputLimits {
  double speed_stale_s = 0.100;
  double geometry_stale_s = 0.500;
  double untrusted_after_s = 2.0;
};

struct PreviewInput {
  bool valid = false;
  double distance_m = 0.0;       // to the start of the next geometry, when received
  double curvature_per_m = 0.0;  // signed, > 0 left-hand
  double cant_m = 0.0;           // outer rail raised
  std::int64_t received_ns = 0;
};

struct InputSnapshot {
  bool have_speed = false;  // a valid speed has ever been received
  bool have_geometry = false;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double curvature_per_m = 0.0;
  double cant_m = 0.0;
  double speed_age_s = std::numeric_limits<double>::infinity();
  double geometry_age_s = std::numeric_limits<double>::infinity();
  bool speed_stale = true;
  bool geometry_stale = true;
  bool untrusted = true;  // no speed yet, or stale beyond untrusted_after_s
  PreviewInput preview;
};

class InputState {
 public:
  explicit InputState(const InputLimits& limits = {}) : limits_(limits) {}

  // Accepted input values (in their ranges), with their receive times.
  void on_motion(const MotionInput& in, std::int64_t rx_ns);
  void on_geometry(const GeometryInput& in, std::int64_t rx_ns);
  void on_preview(const PreviewInputSample& in, std::int64_t rx_ns);

  // The time the monitor started: an input never received counts as stale only once it is
  // overdue from then (at start-up the first frames are a few ms apart, not lost).
  void set_start(std::int64_t start_ns) { start_ns_ = start_ns; }

  InputSnapshot snapshot(std::int64_t now_ns) const;
  const InputLimits& limits() const { return limits_; }

 private:
  InputLimits limits_;
  InputSnapshot latest_;
  std::int64_t speed_ns_ = 0;
  std::int64_t geometry_ns_ = 0;
  std::int64_t start_ns_ = INT64_MIN;
};

}  // namespace derail::monitor
