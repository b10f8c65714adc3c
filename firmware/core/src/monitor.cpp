#include "derail/monitor/monitor.hpp"

#include <cmath>

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/can/messages.hpp"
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

Monitor::~Monitor() = default;

void Monitor::receive(const can::CanFrame& frame, std::int64_t rx_ns) {
  ++counters_.frames_received;
  const can::InputDecodeResult r = decoder_.decode(frame, decoded_);
  if (!r.result.accepted()) {
    ++counters_.frames_rejected;
    last_reject_ns_ = rx_ns;
    return;
  }
  switch (*r.message) {  // an accepted frame is an input
    case can::MessageId::vehicle_motion:
      inputs_.on_speed(decoded_.motion.speed_kmh, decoded_.motion.accel_mps2, decoded_.motion.valid, rx_ns);
      break;
    case can::MessageId::track_geometry:
      inputs_.on_geometry(decoded_.geometry.curvature_per_m, decoded_.geometry.cant_mm, decoded_.geometry.valid, rx_ns);
      break;
    case can::MessageId::track_preview:
      inputs_.on_preview(decoded_.preview.distance_m, decoded_.preview.curvature_per_m, decoded_.preview.cant_mm, rx_ns);
      distance_at_preview_m_ = follower_.distance_m();
      break;
    case can::MessageId::track_quality:
      // In force from the tick that consumes it; a class the map does not hold is counted there.
      quality_.on_received(decoded_.quality.quality_class);
      counters_.quality_not_held = quality_.not_held_frames();
      break;
    default:
      break;
  }
}

const TickReport& Monitor::tick(std::int64_t now_ns, TickFrames& out) {
  if (++counters_.ticks == 1) inputs_.set_start(now_ns);
  const InputSnapshot in = inputs_.snapshot(now_ns);
  // The model runs on the last valid inputs; before any speed arrives the vehicle stands still.
  const double V = in.have_speed ? in.speed_mps : 0.0;
  follower_.advance(V, kTick_s, in.have_geometry ? in.curvature_per_m : 0.0, in.have_geometry ? in.cant_m : 0.0);
  const model::TrackInput track = follower_.track_input(V);
  const model::TickOutput& m = vehicle_.step(track);
  bool model_reset = (m.status & model::kStatusModelReset) != 0;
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
    model_reset = true;
  }
#endif
  if (model_reset) {
    ++counters_.model_resets;
    // Again within the latch time of the previous reset: the fault stays until restart.
    if (within(now_ns, last_reset_ns_, kModelFaultLatch_ns)) model_fault_latched_ = true;
    last_reset_ns_ = now_ns;
  }

  // Y/Q processing at every force sample of the tick (EN 14363: at least every 0.5 m); the tick
  // reports, per wheel, the largest processed value of its samples.
  DqProcessor::WheelValues dq_tick{};
  DqProcessor::WheelFlags has_value{};
  processor_.update_tick(m, V, kTick_s, dq_tick, has_value);
  const CriteriaResult& crit = criteria_.update(m, V * kTick_s, kTick_s);

  AlertInputs a;
  a.dq = 0.0;
  a.dq_wheel = -1;
  for (int w = 0; w < model::kWheels; ++w) {
    const auto i = static_cast<unsigned>(w);
    if (has_value[i] && (a.dq_wheel < 0 || dq_tick[i] > a.dq)) {
      a.dq = dq_tick[i];
      a.dq_wheel = w;
    }
  }
  a.lifted = processor_.any_lifted(&a.lifted_wheel);
  a.unloading = m.unloading_max;
  a.unloading_wheel = m.unloading_max_wheel;
  a.inputs_lost = in.speed_stale || in.geometry_stale;
  a.model_fault = model_fault_latched_ || within(now_ns, last_reset_ns_, kSecond_ns);
  const CriteriaConfig& cc = criteria_.config();
  for (const Criterion c : kCriteria) {
    const CriterionResult& r = crit[c];
    CriterionAlert& x = a.criteria[static_cast<std::size_t>(c)];
    x.drives = (cc.drivers & criterion_bit(c)) != 0 && r.channel >= 0;
    x.level = cc.driver_level;
    x.reason = alert_reason(c);
    x.ratio = r.ratio;
    x.value = shown_as_ratio(c) ? r.ratio : r.value;
    x.wheel = r.wheel;
  }

  report_ = TickReport{};
  const QualityPick pick = quality_.pick();
  if (prediction_ && in.preview.valid) {
    const Preview preview{true, in.preview.distance_m, in.preview.curvature_per_m,
                          in.preview.curvature_per_m == 0.0 ? 0.0 : model::cant_angle_rad(in.preview.cant_m, in.preview.curvature_per_m)};
    const PredictionResult& p = prediction_->update(V, preview, follower_.distance_m() - distance_at_preview_m_, pick);
    if (p.valid) {
      a.prediction = {true, p.predicted_dq, p.predicted_unloading, p.time_to_curve_s};
      report_.predicted_valid = true;
      report_.predicted_dq = p.predicted_dq;
      report_.time_to_curve_s = p.time_to_curve_s;
    }
  }
  // The driver advisory: the lowest safe speed of the track under the train, the transition and
  // the preview.
  if (advisory_) {
    const TransitionGeometry t{follower_.curvature_per_m(), follower_.cant_m(), follower_.target_curvature_per_m(),
                               follower_.target_cant_m()};
    const bool preview_ok = in.preview.valid && std::isfinite(in.preview.curvature_per_m) && std::isfinite(in.preview.cant_m);
    const Geometry ahead{in.preview.curvature_per_m,
                         preview_ok && (in.preview.curvature_per_m != 0.0 || in.preview.cant_m != 0.0)
                             ? model::cant_angle_rad(in.preview.cant_m, in.preview.curvature_per_m)
                             : 0.0};
    report_.advisory = advisory_->update(track, t, preview_ok, ahead, pick);
    report_.safe_speed_kmh = report_.advisory.safe_speed_kmh;
    report_.safe_speed_source = report_.advisory.source;
  } else {
    report_.safe_speed_kmh = model::mps_to_kmh(V);
    report_.safe_speed_source = SafeSpeedSource::current_speed;
  }
  AlertOutput alert = alerts_.update(a, kTick_s);
  if (in.untrusted && in.have_speed && alert.level < AlertLevel::warning) {
    // Speed lost for long: position and state unknown. At least a warning, for inputs lost.
    alert.level = AlertLevel::warning;
    alert.reason = AlertReason::inputs_lost;
  }

  std::uint16_t flags = 0;
  if (in.speed_stale) flags |= can::status_flag::speed_input_stale;
  if (in.geometry_stale) flags |= can::status_flag::track_input_stale;
  if (within(now_ns, last_reject_ns_, kSecond_ns)) flags |= can::status_flag::frames_rejected_last_second;
  if (model_fault_latched_ || within(now_ns, last_reset_ns_, kSecond_ns)) flags |= can::status_flag::model_reset;
  if (m.status & model::kStatusWheelLift) flags |= can::status_flag::wheel_lift;
  if (m.status & model::kStatusFlangeContact) flags |= can::status_flag::flange_contact;
  if (runtime_.can_degraded) flags |= can::status_flag::can_error_passive_or_bus_off;
  if (runtime_.dds_input_lost) flags |= can::status_flag::dds_input_lost;
  if (runtime_.tick_overrun) flags |= can::status_flag::tick_overrun;
  if (quality_.not_held()) flags |= can::status_flag::track_quality_not_held;

  report_.time_ns = now_ns;
  report_.speed_mps = V;
  report_.distance_m = follower_.distance_m();
  report_.curvature_per_m = follower_.curvature_per_m();
  report_.dq_processed_max = a.dq;
  report_.dq_wheel = a.dq_wheel;
  report_.unloading_max = a.unloading;
  report_.flags = flags;
  report_.alert = alert;
  report_.criteria = crit;
  report_.model_status = model_reset ? static_cast<model::StatusFlags>(m.status | model::kStatusModelReset) : m.status;
  report_.quality = quality_.code();
  report_.quality_from_bus = quality_.from_bus();
  report_.quality_not_held = quality_.not_held();
  report_.quality_name = quality_.name();
  report_.quality_pick = pick;
  report_.flanging_wheel = m.flanging_wheel;
  report_.flanging_contact_angle_rad = m.flanging_contact_angle_rad;
  report_.live_nadal_dq = nadal_limit_rad(m.flanging_contact_angle_rad,
                                          settings_.alerts.friction.value_or(settings_.vehicle.friction_coefficient));

  can::DerailmentStatus s;
  s.level = alert.level;
  s.dq_max = a.dq;
  s.wheel = wheel_code(a.dq_wheel);
  s.flags = flags;
  s.dq_limit = alert.dq_limit_in_force;
  std::array<double, model::kWheelsets> sum_y_kN{};
  for (unsigned i = 0; i < static_cast<unsigned>(model::kWheelsets); ++i) sum_y_kN[i] = m.sum_y_N[i] * 1e-3;
  can::DerailmentCriteriaA ca;
  ca.exceeded = crit.exceeded_bits;
  ca.wheel_dq_2m = crit[Criterion::en14363_wheel_dq].value;
  ca.wheel_dq_sustained = crit[Criterion::japanese_duration].value;
  ca.wheel_lv_5ft = crit[Criterion::fra_wheel_lv].value;
  ca.truck_side_lv_5ft = crit[Criterion::fra_truck_side_lv].value;
  can::DerailmentCriteriaB cb;
  cb.track_shift_kN = crit[Criterion::en14363_track_shift].value;
  cb.axle_lateral_ratio = crit[Criterion::fra_axle_lateral].value;
  cb.wheel_unloading_5ft = crit[Criterion::fra_wheel_unloading].value;
  cb.weinstock_sum = crit[Criterion::weinstock_axle_sum].value;
  cb.unloading_max = m.unloading_max;
  const auto status = outputs_.status(s, dq_tick, sum_y_kN, ca, cb);
  out.count = 0;
  for (const auto& f : status) out.frame[static_cast<unsigned>(out.count++)] = f;

  // The alert and its advisory: on every level change and at 10 Hz.
  const bool level_changed = alert.level != previous_level_;
  previous_level_ = alert.level;
  if (level_changed || !within(now_ns, last_alert_ns_, kAlertPeriod_ns)) {
    can::DerailmentAlert r;
    r.level = alert.level;
    r.dq = alert.value;
    r.wheel = wheel_code(alert.wheel);
    r.reason = alert.reason;
    r.time_to_limit_s = alert.time_to_limit_s;
    r.safe_speed_kmh = report_.safe_speed_kmh;
    r.safe_speed_source = report_.safe_speed_source;
    out.frame[static_cast<unsigned>(out.count++)] = outputs_.alert(r);
    last_alert_ns_ = now_ns;
    ++counters_.alerts_sent;
  }
  if (!within(now_ns, last_health_ns_, kSecond_ns)) {
    can::MonitorHealth h;
    h.rejected_frames = static_cast<std::uint32_t>(counters_.frames_rejected);
    h.overruns = runtime_.overruns;
    h.cycle_max_us = runtime_.cycle_max_us;
    out.frame[static_cast<unsigned>(out.count++)] = outputs_.health(h);
    last_health_ns_ = now_ns;
  }
  // The limits in force: at the first tick, every second and whenever one changes as the bus shows
  // it (at the signals' resolution: the live Nadal limits move by far less every tick).
  can::DerailmentLimits l;
  const AlertThresholds& th = alerts_.thresholds();
  l.caution_dq = th.caution_dq;
  l.warning_dq = th.warning_dq;
  l.critical_dq = alerts_.critical_limit();
  l.wheel_nadal = crit.wheel_nadal_min;
  l.weinstock_limit = crit.weinstock_limit_min;
  l.track_shift_kN = crit.track_shift_limit_kN;
  const can::CanFrame shown = can::encode(l).frame;  // counter 0 in both: payloads compared
  if (!(shown == last_limits_shown_) || !within(now_ns, last_limits_ns_, kSecond_ns)) {
    out.frame[static_cast<unsigned>(out.count++)] = outputs_.limits(l);
    last_limits_shown_ = shown;
    last_limits_ns_ = now_ns;
  }
  // The track quality class in force: at the first tick, every second and on every change (of the
  // class, where it came from, whether it is held, or the count of classes not held as
  // QF_NotHeldFrames shows it: saturated). Compared as values, not encoded every tick.
  can::TrackQualityInForce q;
  q.quality_class = quality_.code();
  q.from_bus = quality_.from_bus();
  q.not_held = quality_.not_held();
  constexpr auto kMaxShown = static_cast<std::uint64_t>(
      can::track_quality_in_force::kSignals[can::track_quality_in_force::not_held_frames].max);
  q.not_held_frames = static_cast<std::uint32_t>(quality_.not_held_frames() < kMaxShown ? quality_.not_held_frames() : kMaxShown);
  if (!(q == last_quality_shown_) || !within(now_ns, last_quality_ns_, kSecond_ns)) {
    out.frame[static_cast<unsigned>(out.count++)] = outputs_.quality(q);
    last_quality_shown_ = q;
    last_quality_ns_ = now_ns;
  }
  counters_.frames_sent += static_cast<std::uint64_t>(out.count);
  return report_;
}

}  // namespace derail::monitor
