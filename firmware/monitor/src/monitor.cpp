#include "derail/monitor/monitor.hpp"

#include <cmath>

#include "derail/model/body_index.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::monitor {
namespace {

constexpr std::int64_t kSecond_ns = 1'000'000'000;
constexpr std::int64_t kAlertPeriod_ns = 100'000'000;  // 10 Hz while above normal

std::array<double, model::kWheelsets> offsets_behind(const model::Vehicle& v) {
  const auto& x = v.dynamics().topology().body_x_m;
  const auto at = [&](int wheelset) { return x[static_cast<unsigned>(model::wheelset_body(wheelset))]; };
  std::array<double, model::kWheelsets> behind{};
  for (int i = 0; i < model::kWheelsets; ++i) behind[static_cast<unsigned>(i)] = at(0) - at(i);
  return behind;
}

bool within(std::int64_t now, std::int64_t then, std::int64_t span) { return then >= 0 && now - then < span; }

}  // namespace

Monitor::Monitor(const MonitorSettings& settings, const CurvingMap* map)
    : settings_(settings),
      vehicle_(settings.vehicle, settings.contact_table),
      inputs_(settings.inputs),
      follower_(settings.track, offsets_behind(vehicle_)),
      processor_(settings.processing),
      criteria_(settings.criteria, vehicle_.dynamics().static_wheel_load_N(), settings.contact_angle),
      alerts_(settings.alerts),
      quality_(map, settings.track_quality) {
  if (map != nullptr) {
    prediction_.emplace(*map, settings.prediction);
    advisory_.emplace(*map, settings.prediction.caution_dq, settings.prediction.caution_unloading);
  }
}

void Monitor::reject(std::int64_t rx_ns) {
  ++counters_.inputs_received;
  ++counters_.inputs_rejected;
  last_reject_ns_ = rx_ns;
}

void Monitor::receive(const InputSample& in, std::int64_t rx_ns) {
  if (!within_ranges(in)) {
    reject(rx_ns);
    return;
  }
  ++counters_.inputs_received;
  if (in.motion) inputs_.on_motion(*in.motion, rx_ns);
  if (in.geometry) inputs_.on_geometry(*in.geometry, rx_ns);
  if (in.preview) {
    inputs_.on_preview(*in.preview, rx_ns);
    distance_at_preview_m_ = follower_.distance_m();
  }
  if (in.quality) {
    // In force from the tick that consumes it; a class the map does not hold is counted there.
    quality_.on_received(*in.quality);
    counters_.quality_not_held = quality_.not_held_frames();
  }
}

struct Monitor::ModelStep {
  double speed_mps = 0.0;
  model::TrackInput track;
  const model::TickOutput* out = nullptr;
  bool reset = false;
};

struct Monitor::Processed {
  DqProcessor::WheelValues dq{};  // per wheel, the largest processed value of the tick's samples
  AlertInputs alert_in;
  const CriteriaResult* criteria = nullptr;
};

const TickReport& Monitor::tick(std::int64_t now_ns) {
  if (++counters_.ticks == 1) inputs_.set_start(now_ns);
  const InputSnapshot in = inputs_.snapshot(now_ns);
  const ModelStep step = step_model(in, now_ns);
  Processed p = process(step);
  const QualityPick pick = quality_.pick();
  report_ = TickReport{};
  look_ahead(in, step, pick, p.alert_in);
  const AlertOutput alert = decide_alert(in, p.alert_in, now_ns);
  fill_report(step, p, alert, status_flags(in, *step.out, now_ns), pick, now_ns);
  schedule_reports(now_ns);
  return report_;
}

// The alert with its advisory: on every level change and at 10 Hz; the health: at 1 Hz.
void Monitor::schedule_reports(std::int64_t now_ns) {
  const bool level_changed = report_.alert.level != previous_level_;
  previous_level_ = report_.alert.level;
  report_.alert_due = level_changed || !within(now_ns, last_alert_ns_, kAlertPeriod_ns);
  if (report_.alert_due) {
    last_alert_ns_ = now_ns;
    ++counters_.alerts_sent;
  }
  report_.health_due = !within(now_ns, last_health_ns_, kSecond_ns);
  if (report_.health_due) last_health_ns_ = now_ns;
}

// The track followed at the speed in force and the model stepped on it. The model runs on the last
// valid inputs; before any speed arrives the vehicle stands still.
Monitor::ModelStep Monitor::step_model(const InputSnapshot& in, std::int64_t now_ns) {
  ModelStep s;
  s.speed_mps = in.have_speed ? in.speed_mps : 0.0;
  follower_.advance(s.speed_mps, kTick_s, in.have_geometry ? in.curvature_per_m : 0.0,
                    in.have_geometry ? in.cant_m : 0.0);
  s.track = follower_.track_input(s.speed_mps);
  s.out = &vehicle_.step(s.track);
  s.reset = (s.out->status & model::kStatusModelReset) != 0;
#if defined(DERAIL_MONITOR_TEST_HOOKS)
  // The test hook (test builds only): a forced reset, on request (MonitorTestAccess) or at the
  // ticks a test image is built with (firmware/m7: derail-m7-model-reset).
#if defined(DERAIL_MONITOR_TEST_RESET_TICKS)
  constexpr std::uint64_t kForcedResetTicks[] = {DERAIL_MONITOR_TEST_RESET_TICKS};
  for (const std::uint64_t t : kForcedResetTicks) {
    if (counters_.ticks == t) forced_reset_ = true;
  }
#endif
  if (forced_reset_) {
    forced_reset_ = false;
    vehicle_.reset();
    s.reset = true;
  }
#endif
  if (s.reset) {
    ++counters_.model_resets;
    // Again within the latch time of the previous reset: the fault stays until restart.
    if (within(now_ns, last_reset_ns_, kModelFaultLatch_ns)) model_fault_latched_ = true;
    last_reset_ns_ = now_ns;
  }
  return s;
}

// Y/Q processing at every force sample of the tick (EN 14363: at least every 0.5 m) and the
// criteria; the tick reports, per wheel, the largest processed value of its samples.
Monitor::Processed Monitor::process(const ModelStep& step) {
  const model::TickOutput& m = *step.out;
  const double V = step.speed_mps;
  Processed p;
  DqProcessor::WheelFlags has_value{};
  processor_.update_tick(m, V, kTick_s, p.dq, has_value);
  p.criteria = &criteria_.update(m, V * kTick_s, kTick_s);
  AlertInputs& a = p.alert_in;
  a.dq = 0.0;
  a.dq_wheel = -1;
  for (int w = 0; w < model::kWheels; ++w) {
    const auto i = static_cast<unsigned>(w);
    if (has_value[i] && (a.dq_wheel < 0 || p.dq[i] > a.dq)) {
      a.dq = p.dq[i];
      a.dq_wheel = w;
    }
  }
  a.lifted = processor_.any_lifted(&a.lifted_wheel);
  a.unloading = m.unloading_max;
  a.unloading_wheel = m.unloading_max_wheel;
  const CriteriaConfig& cc = criteria_.config();
  for (const Criterion c : kCriteria) {
    const CriterionResult& r = (*p.criteria)[c];
    CriterionAlert& x = a.criteria[static_cast<std::size_t>(c)];
    x.drives = (cc.drivers & criterion_bit(c)) != 0 && r.channel >= 0;
    x.level = cc.driver_level;
    x.reason = alert_reason(c);
    x.ratio = r.ratio;
    x.value = shown_as_ratio(c) ? r.ratio : r.value;
    x.wheel = r.wheel;
  }
  return p;
}

// The prediction for the previewed geometry, and the driver advisory: the lowest safe speed of the
// track under the train, the transition and the preview, for the track quality class in force.
void Monitor::look_ahead(const InputSnapshot& in, const ModelStep& step, QualityPick pick, AlertInputs& a) {
  const double V = step.speed_mps;
  if (prediction_ && in.preview.valid) {
    const Preview preview{
        true, in.preview.distance_m, in.preview.curvature_per_m,
        in.preview.curvature_per_m == 0.0 ? 0.0 : model::cant_angle_rad(in.preview.cant_m, in.preview.curvature_per_m)};
    const PredictionResult& p = prediction_->update(V, preview, follower_.distance_m() - distance_at_preview_m_, pick);
    if (p.valid) {
      a.prediction = {true, p.predicted_dq, p.predicted_unloading, p.time_to_curve_s};
      report_.predicted_valid = true;
      report_.predicted_dq = p.predicted_dq;
      report_.time_to_curve_s = p.time_to_curve_s;
    }
  }
  if (!advisory_) {
    report_.safe_speed_kmh = model::mps_to_kmh(V);
    report_.safe_speed_source = SafeSpeedSource::current_speed;
    return;
  }
  const TransitionGeometry t{follower_.curvature_per_m(), follower_.cant_m(), follower_.target_curvature_per_m(),
                             follower_.target_cant_m()};
  const bool preview_ok =
      in.preview.valid && std::isfinite(in.preview.curvature_per_m) && std::isfinite(in.preview.cant_m);
  const Geometry ahead{in.preview.curvature_per_m,
                       preview_ok && (in.preview.curvature_per_m != 0.0 || in.preview.cant_m != 0.0)
                           ? model::cant_angle_rad(in.preview.cant_m, in.preview.curvature_per_m)
                           : 0.0};
  report_.advisory = advisory_->update(step.track, t, preview_ok, ahead, pick);
  report_.safe_speed_kmh = report_.advisory.safe_speed_kmh;
  report_.safe_speed_source = report_.advisory.source;
}

AlertOutput Monitor::decide_alert(const InputSnapshot& in, AlertInputs& a, std::int64_t now_ns) {
  a.inputs_lost = in.speed_stale || in.geometry_stale;
  a.model_fault = model_fault_latched_ || within(now_ns, last_reset_ns_, kSecond_ns);
  AlertOutput alert = alerts_.update(a, kTick_s);
  if (in.untrusted && in.have_speed && alert.level < AlertLevel::warning) {
    // Speed lost for long: position and state unknown. At least a warning, for inputs lost.
    alert.level = AlertLevel::warning;
    alert.reason = AlertReason::inputs_lost;
  }
  return alert;
}

std::uint16_t Monitor::status_flags(const InputSnapshot& in, const model::TickOutput& m, std::int64_t now_ns) const {
  std::uint16_t flags = 0;
  if (in.speed_stale) flags |= status_flag::speed_input_stale;
  if (in.geometry_stale) flags |= status_flag::track_input_stale;
  if (within(now_ns, last_reject_ns_, kSecond_ns)) flags |= status_flag::frames_rejected_last_second;
  if (model_fault_latched_ || within(now_ns, last_reset_ns_, kSecond_ns)) flags |= status_flag::model_reset;
  if ((m.status & model::kStatusWheelLift) != 0) flags |= status_flag::wheel_lift;
  if ((m.status & model::kStatusFlangeContact) != 0) flags |= status_flag::flange_contact;
  if (runtime_.can_degraded) flags |= status_flag::can_error_passive_or_bus_off;
  if (runtime_.dds_input_lost) flags |= status_flag::dds_input_lost;
  if (runtime_.tick_overrun) flags |= status_flag::tick_overrun;
  if (quality_.not_held()) flags |= status_flag::track_quality_not_held;
  return flags;
}

void Monitor::fill_report(const ModelStep& step, const Processed& p, const AlertOutput& alert, std::uint16_t flags,
                          QualityPick pick, std::int64_t now_ns) {
  const model::TickOutput& m = *step.out;
  TickReport& r = report_;
  r.time_ns = now_ns;
  r.speed_mps = step.speed_mps;
  r.distance_m = follower_.distance_m();
  r.curvature_per_m = follower_.curvature_per_m();
  r.dq_processed_max = p.alert_in.dq;
  r.dq_wheel = p.alert_in.dq_wheel;
  r.unloading_max = p.alert_in.unloading;
  r.flags = flags;
  r.alert = alert;
  r.criteria = *p.criteria;
  r.model_status = step.reset ? static_cast<model::StatusFlags>(m.status | model::kStatusModelReset) : m.status;
  r.quality = quality_.code();
  r.quality_from_bus = quality_.from_bus();
  r.quality_not_held = quality_.not_held();
  r.quality_name = quality_.name();
  r.quality_pick = pick;
  r.quality_not_held_frames = quality_.not_held_frames();
  r.flanging_wheel = m.flanging_wheel;
  r.flanging_contact_angle_rad = m.flanging_contact_angle_rad;
  r.live_nadal_dq = nadal_limit_rad(m.flanging_contact_angle_rad,
                                    settings_.alerts.friction.value_or(settings_.vehicle.friction_coefficient));
  r.wheel_dq = p.dq;
  r.wheelset_sum_y_N = m.sum_y_N;
  r.caution_dq = alerts_.thresholds().caution_dq;
  r.warning_dq = alerts_.thresholds().warning_dq;
  r.critical_dq = alerts_.critical_limit();
  r.inputs_rejected = counters_.inputs_rejected;
  r.overruns = runtime_.overruns;
  r.fault = runtime_.fault;
  r.cycle_max_us = runtime_.cycle_max_us;
}

}  // namespace derail::monitor
