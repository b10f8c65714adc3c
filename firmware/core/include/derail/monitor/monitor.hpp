#pragma once
// The monitor's 200 Hz tick, as data (docs/architecture.md): frames in -> E2E-checked inputs -> track
// follower -> model step -> Y/Q processing -> alert logic -> frames out. The same object runs live
// (`derail monitor`, driven by the clock) and in virtual time (`derail replay`, driven by a log).
// After construction nothing here allocates, locks, blocks or throws.
#include <array>
#include <cstdint>
#include <optional>

#include "derail/can/can_frame.hpp"
#include "derail/can/input_decoder.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/monitor/alert_logic.hpp"
#include "derail/monitor/criteria.hpp"
#include "derail/monitor/dq_processor.hpp"
#include "derail/monitor/driver_advisory.hpp"
#include "derail/monitor/input_state.hpp"
#include "derail/monitor/nadal.hpp"
#include "derail/monitor/output_frames.hpp"
#include "derail/monitor/prediction_ahead.hpp"
#include "derail/monitor/quality_in_force.hpp"
#include "derail/monitor/track_follower.hpp"

namespace derail::monitor {


struct MonitorSettings {
  model::VehicleParams vehicle;
  // The vehicle's contact table when the host loaded it from a file (it outlives the monitor);
  // null: the built-in one of vehicle.contact_table_hash. Not part of a settings block.
  const model::ContactGeometry* contact_table = nullptr;
  PredictionConfig prediction;  // caution limits of the prediction ahead
  InputLimits inputs;
  TrackFollowerConfig track;
  DqProcessorConfig processing;
  AlertThresholds alerts;
  CriteriaConfig criteria;
  // The track quality class the prediction and the advisory assume until the train's bus names one
  // ([track] quality; a class the map holds: the start-up checks it).
  QualityName track_quality = kDefaultTrackQualityName;
  // Where the Nadal limits of the criteria take a live contact angle from (contact_angle_hook.hpp).
  ContactAngleSource contact_angle = model_contact_angle;
};

// What the live loop and the transports report (DS_Flags bits 6, 7, 8; MonitorHealth).
struct RuntimeStatus {
  bool can_degraded = false;   // error passive or bus-off
  bool dds_input_lost = false;
  bool tick_overrun = false;   // the last period was overrun
  std::uint32_t overruns = 0;
  std::uint32_t cycle_max_us = 0;
};

// What one tick did, for the replay timeline, the exit summary and the tests.
struct TickReport {
  std::int64_t time_ns = 0;
  double speed_mps = 0.0;
  double distance_m = 0.0;
  double curvature_per_m = 0.0;  // at the leading wheelset
  double dq_processed_max = 0.0;  // the largest over the wheels and the tick's force samples
  int dq_wheel = -1;
  double unloading_max = 0.0;
  std::uint16_t flags = 0;       // DS_Flags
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
  model::StatusFlags model_status = model::kStatusOk;
  // Nadal's limit of the flanging wheel, live: the model's contact angle of the wheel with the
  // steepest contact (the flange's when it flanges) with the configured friction (alerts.friction,
  // else the vehicle's). For the alert logic to compare with; NaN if no wheel touches.
  int flanging_wheel = -1;
  double flanging_contact_angle_rad = 0.0;
  double live_nadal_dq = 0.0;
};

struct MonitorCounters {
  std::uint64_t ticks = 0;
  std::uint64_t frames_received = 0;
  std::uint64_t frames_rejected = 0;  // all reasons, unknown ids included
  std::uint64_t frames_sent = 0;
  std::uint64_t model_resets = 0;   // each one raises the model fault (Monitor::kModelFaultLatch_ns)
  std::uint64_t alerts_sent = 0;
  std::uint64_t quality_not_held = 0;  // TrackQuality frames with a class the map does not hold
};

// Output frames of one tick: status, wheels A/B, axle forces, criteria A/B, and possibly alert,
// health, limits and the track quality class in force.
struct TickFrames {
  std::array<can::CanFrame, OutputFrames::kStatusFrames + 4> frame{};
  int count = 0;
};

struct MonitorTestAccess;  // test builds only (tests/monitor/monitor_test_access.hpp)

class Monitor {
 public:
  static constexpr double kTick_s = model::Vehicle::kTick_s;
  static constexpr std::int64_t kTick_ns = model::Vehicle::kTick_ns;
  // A model reset is a fault the train hears about (docs/criteria.md, "Model fault"): from the
  // reset's tick the alert is at least warning, reason model_fault, for as long as the model_reset
  // flag shows it (1 s), then it clears by the hysteresis. A model that resets again within this
  // time of its previous reset latches the model fault until restart: a model that cannot hold
  // the running state for 10 s is not a transient. 10 s: after a reset the model restarts from
  // static equilibrium on straight track and settles into the curve within a few seconds (the
  // carbody's lowest modes, about 1 Hz at 10-20 % damping, decay by e in about 1-1.5 s); 10 s is
  // several times that, 556 m at 200 km/h, short enough that a model failing in one curve latches.
  static constexpr std::int64_t kModelFaultLatch_ns = 10'000'000'000;

  // `map` may be null (no prediction ahead); it must outlive the monitor.
  Monitor(const MonitorSettings& settings, const CurvingMap* map);
  ~Monitor();

  // A received frame, before the tick that consumes it.
  void receive(const can::CanFrame& frame, std::int64_t rx_ns);
  void set_runtime_status(const RuntimeStatus& s) { runtime_ = s; }

  // One tick at now_ns; the frames to send are written to `out`.
  const TickReport& tick(std::int64_t now_ns, TickFrames& out);

  const MonitorCounters& counters() const { return counters_; }
  const TickReport& report() const { return report_; }
  const model::Vehicle& vehicle() const { return vehicle_; }
  const can::InputDecoder& decoder() const { return decoder_; }
  const QualityInForce& quality() const { return quality_; }
  // The model fault is latched (a second reset within kModelFaultLatch_ns): until restart.
  bool model_fault_latched() const { return model_fault_latched_; }

 private:
  MonitorSettings settings_;
  std::optional<PredictionAhead> prediction_;
  std::optional<DriverAdvisory> advisory_;
  model::Vehicle vehicle_;
  can::InputDecoder decoder_;
  can::InputFrames decoded_;
  InputState inputs_;
  TrackFollower follower_;
  DqProcessor processor_;
  CriteriaEvaluator criteria_;
  AlertLogic alerts_;
  OutputFrames outputs_;
  QualityInForce quality_;
  RuntimeStatus runtime_;
  TickReport report_;
  MonitorCounters counters_;
  double distance_at_preview_m_ = 0.0;
  std::int64_t last_reject_ns_ = -1;
  std::int64_t last_reset_ns_ = -1;
  std::int64_t last_alert_ns_ = -1;
  std::int64_t last_health_ns_ = -1;
  std::int64_t last_limits_ns_ = -1;
  can::CanFrame last_limits_shown_{};  // the last limits sent, encoded with counter 0
  std::int64_t last_quality_ns_ = -1;
  can::TrackQualityInForce last_quality_shown_{};  // the last one sent (its counter 0)
  AlertLevel previous_level_ = AlertLevel::normal;
  bool model_fault_latched_ = false;
  // Test builds only: MonitorTestAccess sets it, and a tick compiled with DERAIL_MONITOR_TEST_HOOKS
  // resets the model as a state out of bounds would. The product's tick never reads it.
  bool forced_reset_ = false;
  friend struct MonitorTestAccess;
};

}  // namespace derail::monitor
