#pragma once
// The monitor's 200 Hz tick, as data (docs/architecture.md): input samples in -> track follower ->
// model step -> Y/Q processing and criteria -> prediction and advisory -> alert -> the tick's
// report out. It knows no transport: the CAN edge (can_monitor.hpp) and the DDS port turn their
// messages into InputSample and the report into theirs. The same object runs live (`derail
// monitor`, driven by the clock) and in virtual time (`derail replay`, driven by a log). After
// construction nothing here allocates, locks, blocks or throws.
#include <array>
#include <cstdint>
#include <optional>

#include "derail/model/vehicle.hpp"
#include "derail/monitor/alert_logic.hpp"
#include "derail/monitor/criteria.hpp"
#include "derail/monitor/dq_processor.hpp"
#include "derail/monitor/driver_advisory.hpp"
#include "derail/monitor/input_sample.hpp"
#include "derail/monitor/input_state.hpp"
#include "derail/monitor/monitor_fault.hpp"
#include "derail/monitor/nadal.hpp"
#include "derail/monitor/prediction_ahead.hpp"
#include "derail/monitor/quality_in_force.hpp"
#include "derail/monitor/status_flags.hpp"
#include "derail/monitor/tick_report.hpp"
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
  bool can_degraded = false;  // error passive or bus-off
  bool dds_input_lost = false;
  bool tick_overrun = false;  // the last period was overrun
  std::uint32_t overruns = 0;
  std::uint32_t cycle_max_us = 0;
  MonitorFault fault = MonitorFault::none;  // MH_Fault the port reports: a missed tick deadline
};

struct MonitorCounters {
  std::uint64_t ticks = 0;
  // Inputs from any transport: a CAN frame, a DDS sample; rejected for any reason, unknown ids included.
  std::uint64_t inputs_received = 0;
  std::uint64_t inputs_rejected = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t model_resets = 0;  // each one raises the model fault (Monitor::kModelFaultLatch_ns)
  std::uint64_t alerts_sent = 0;
  std::uint64_t quality_not_held = 0;  // TrackQuality frames with a class the map does not hold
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
  ~Monitor() = default;

  // A received input, before the tick that consumes it. A sample outside the input ranges is
  // rejected whole (counted, DS_Flags bit 2 for a second).
  void receive(const InputSample& sample, std::int64_t rx_ns);
  // A message its transport refused (E2E, unknown id, bad length): counted as received and rejected.
  void reject(std::int64_t rx_ns);
  // Frames a transport sent for the last tick (MonitorCounters::frames_sent).
  void count_sent(std::uint64_t frames) { counters_.frames_sent += frames; }
  void set_runtime_status(const RuntimeStatus& s) { runtime_ = s; }

  // One tick at now_ns, as a sequence of phases over data: the inputs in force, the track
  // followed, the model stepped, Y/Q processed and the criteria evaluated, the prediction and the
  // advisory, the alert, the tick's report (with which of the timed reports are due).
  const TickReport& tick(std::int64_t now_ns);

  const MonitorCounters& counters() const { return counters_; }
  const TickReport& report() const { return report_; }
  const model::Vehicle& vehicle() const { return vehicle_; }
  const QualityInForce& quality() const { return quality_; }
  // The model fault is latched (a second reset within kModelFaultLatch_ns): until restart.
  bool model_fault_latched() const { return model_fault_latched_; }

 private:
  struct ModelStep;  // the model's tick: speed, track input, its output, whether it reset
  struct Processed;  // Y/Q processing and criteria: what the alert logic and the report take
  ModelStep step_model(const InputSnapshot& in, std::int64_t now_ns);
  Processed process(const ModelStep& step);
  void look_ahead(const InputSnapshot& in, const ModelStep& step, QualityPick pick, AlertInputs& alert_in);
  AlertOutput decide_alert(const InputSnapshot& in, AlertInputs& alert_in, std::int64_t now_ns);
  std::uint16_t status_flags(const InputSnapshot& in, const model::TickOutput& m, std::int64_t now_ns) const;
  void schedule_reports(std::int64_t now_ns);
  void fill_report(const ModelStep& step, const Processed& p, const AlertOutput& alert, std::uint16_t flags,
                   QualityPick pick, std::int64_t now_ns);

  MonitorSettings settings_;
  std::optional<PredictionAhead> prediction_;
  std::optional<DriverAdvisory> advisory_;
  model::Vehicle vehicle_;
  InputState inputs_;
  TrackFollower follower_;
  DqProcessor processor_;
  CriteriaEvaluator criteria_;
  AlertLogic alerts_;
  QualityInForce quality_;
  RuntimeStatus runtime_;
  TickReport report_;
  MonitorCounters counters_;
  double distance_at_preview_m_ = 0.0;
  std::int64_t last_reject_ns_ = -1;
  std::int64_t last_reset_ns_ = -1;
  std::int64_t last_alert_ns_ = -1;
  std::int64_t last_health_ns_ = -1;
  AlertLevel previous_level_ = AlertLevel::normal;
  bool model_fault_latched_ = false;
  // Test builds only: MonitorTestAccess sets it, and a tick compiled with DERAIL_MONITOR_TEST_HOOKS
  // resets the model as a state out of bounds would. The product's tick never reads it.
  bool forced_reset_ = false;
  friend struct MonitorTestAccess;
};

}  // namespace derail::monitor
