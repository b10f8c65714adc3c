#pragma once
// What a transport hands the monitor: the inputs of one received message in the core's words and SI
// units, each part present or not (a CAN frame carries one part; a DDS track-input sample carries
// up to four). The monitor judges it the same way whatever carried it: the ranges below, all or
// nothing, then validity and finiteness (input_state.hpp). A transport converts its units at its
// edge (km/h and mm on CAN and DDS).
#include <optional>

#include "derail/monitor/track_quality.hpp"

namespace derail::monitor {

struct MotionInput {
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  bool valid = false;  // the sender's own validity of speed and acceleration
};

struct GeometryInput {
  double curvature_per_m = 0.0;  // signed, > 0 left-hand
  double cant_m = 0.0;           // raise of the outer rail
  bool valid = false;
};

// The next geometry, distance_m ahead of where the train was when it was received.
struct PreviewInputSample {
  double distance_m = 0.0;
  double curvature_per_m = 0.0;
  double cant_m = 0.0;
};

struct InputSample {
  std::optional<MotionInput> motion;
  std::optional<GeometryInput> geometry;
  std::optional<PreviewInputSample> preview;
  std::optional<TrackQualityCode> quality;  // any code: the monitor judges whether the map holds it
};

// The interface's ranges of the inputs (io/derail.dbc's signal ranges, in SI units: a test keeps
// them equal). A present part with a value outside its range, or not finite, rejects the sample.
struct InputRange {
  double min = 0.0;
  double max = 0.0;
};
struct InputRanges {
  InputRange speed_mps;
  InputRange accel_mps2;
  InputRange curvature_per_m;
  InputRange cant_m;
  InputRange preview_distance_m;
  InputRange preview_curvature_per_m;
  InputRange preview_cant_m;
};
extern const InputRanges kInputRanges;

bool within_ranges(const InputSample& sample, const InputRanges& ranges = kInputRanges);

}  // namespace derail::monitor
