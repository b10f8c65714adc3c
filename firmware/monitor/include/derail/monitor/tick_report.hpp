#pragma once
// What one tick did, as one value: the monitor's output in the core's words and SI units. The
// transports' edges make their messages from it (the CAN frames: can_output_schedule.hpp), the
// replay timeline, the exit summary and the tests read it.
#include <array>
#include <cstdint>

#include "derail/model/tick_output.hpp"
#include "derail/model/wheel_index.hpp"
#include "derail/monitor/alert_logic.hpp"
#include "derail/monitor/criteria.hpp"
#include "derail/monitor/driver_advisory.hpp"
#include "derail/monitor/monitor_fault.hpp"
#include "derail/monitor/track_quality.hpp"

namespace derail::monitor {

struct TickReport {
  std::int64_t time_ns = 0;
  double speed_mps = 0.0;
  double distance_m = 0.0;
  double curvature_per_m = 0.0;   // at the leading wheelset
  double dq_processed_max = 0.0;  // the largest over the wheels and the tick's force samples
  int dq_wheel = -1;
  double unloading_max = 0.0;
  std::uint16_t flags = 0;  // DS_Flags
  AlertOutput alert;
  bool predicted_valid = false;  // the prediction for the previewed geometry
  double predicted_dq = 0.0;
  double time_to_curve_s = 0.0;
  // The driver advisory (DA_SafeSpeedKmh and DA_SafeSpeedSource): without a curving map the
  // current speed, source current_speed.
  double safe_speed_kmh = 0.0;
  SafeSpeedSource safe_speed_source = SafeSpeedSource::current_speed;
  Advisory advisory;
  // The track quality class in force (QualityInForce): its code (QF_Class), where it came from,
  // whether the map holds it (not: the envelope is looked up, DS_Flags bit 9), its name (nullptr
  // for a code the map does not name) and the values looked up.
  TrackQualityCode quality = kDefaultTrackQuality;
  bool quality_from_bus = false;
  bool quality_not_held = false;
  const char* quality_name = nullptr;
  QualityPick quality_pick{};
  CriteriaResult criteria;
  // What the status outputs carry beside: the tick's processed Y/Q per wheel (the largest of its
  // samples), the lateral force per wheelset at the tick's end, the Y/Q limits of the levels.
  std::array<double, model::kWheels> wheel_dq{};
  std::array<double, model::kWheelsets> wheelset_sum_y_N{};
  double caution_dq = 0.0;
  double warning_dq = 0.0;
  double critical_dq = 0.0;                   // the critical limit in force
  std::uint64_t quality_not_held_frames = 0;  // TrackQuality frames naming a class not held, since start
  // The health figures at this tick: inputs rejected since start, the port's overruns and longest cycle.
  std::uint64_t inputs_rejected = 0;
  std::uint32_t overruns = 0;
  std::uint32_t cycle_max_us = 0;
  MonitorFault fault = MonitorFault::none;  // MH_Fault of a running monitor: its pair failed
  // The timed reports due at this tick, whatever carries them: the alert with its advisory on every
  // level change and at 10 Hz, the health at 1 Hz.
  bool alert_due = false;
  bool health_due = false;
  model::StatusFlags model_status = model::kStatusOk;
  // Nadal's limit of the flanging wheel, live: the model's contact angle of the wheel with the
  // steepest contact (the flange's when it flanges) with the configured friction (alerts.friction,
  // else the vehicle's). For the alert logic to compare with; NaN if no wheel touches.
  int flanging_wheel = -1;
  double flanging_contact_angle_rad = 0.0;
  double live_nadal_dq = 0.0;
};

}  // namespace derail::monitor
