// CAN typed messages <-> DDS samples. Ranges come from the frame set table (io/can), so DDS
// inputs are accepted exactly where a CAN frame would be.
#include "derail/dds/can_conversion.hpp"
#include "derail/dds/vocabulary.hpp"

#include <cmath>
#include <cstring>

#include "derail/can/frame_set.hpp"

namespace derail::dds {

namespace {
bool in_range(double value, const can::SignalDescriptor& signal) {
  return std::isfinite(value) && value >= signal.min && value <= signal.max;
}

std::uint8_t alive_counter(std::uint32_t sequence_number) { return static_cast<std::uint8_t>(sequence_number & 0x0FU); }

// Same numbering on both sides (checked below); an out-of-range DDS enum (a foreign sender)
// maps to the most severe level rather than to "normal".
static_assert(static_cast<int>(derail_ALERT_NORMAL) == static_cast<int>(monitor::AlertLevel::normal));
static_assert(static_cast<int>(derail_ALERT_CAUTION) == static_cast<int>(monitor::AlertLevel::caution));
static_assert(static_cast<int>(derail_ALERT_WARNING) == static_cast<int>(monitor::AlertLevel::warning));
static_assert(static_cast<int>(derail_ALERT_CRITICAL) == static_cast<int>(monitor::AlertLevel::critical));
static_assert(static_cast<int>(derail_REASON_DQ_NOW) == static_cast<int>(monitor::AlertReason::dq_now));
static_assert(static_cast<int>(derail_REASON_DQ_PREDICTED_AHEAD) ==
              static_cast<int>(monitor::AlertReason::dq_predicted_ahead));
static_assert(static_cast<int>(derail_REASON_WHEEL_LIFT) == static_cast<int>(monitor::AlertReason::wheel_lift));
static_assert(static_cast<int>(derail_REASON_INPUTS_LOST) == static_cast<int>(monitor::AlertReason::inputs_lost));
static_assert(static_cast<int>(derail_REASON_WHEEL_UNLOADING) ==
              static_cast<int>(monitor::AlertReason::wheel_unloading));
static_assert(static_cast<int>(derail_REASON_TRACK_SHIFT_FORCE) ==
              static_cast<int>(monitor::AlertReason::track_shift_force));
static_assert(static_cast<int>(derail_SAFE_SPEED_CURRENT_SPEED) ==
              static_cast<int>(monitor::SafeSpeedSource::current_speed));
static_assert(static_cast<int>(derail_SAFE_SPEED_UNDER_TRAIN) ==
              static_cast<int>(monitor::SafeSpeedSource::under_train));
static_assert(static_cast<int>(derail_SAFE_SPEED_TRANSITION) == static_cast<int>(monitor::SafeSpeedSource::transition));
static_assert(static_cast<int>(derail_SAFE_SPEED_AHEAD) == static_cast<int>(monitor::SafeSpeedSource::ahead));
static_assert(static_cast<int>(derail_REASON_MODEL_FAULT) == static_cast<int>(monitor::AlertReason::model_fault));
static_assert(static_cast<int>(derail_REASON_CHANNEL_DISAGREEMENT) ==
              static_cast<int>(monitor::AlertReason::channel_disagreement));
constexpr int kLastReason = static_cast<int>(monitor::AlertReason::channel_disagreement);
static_assert(monitor::kAlertReasons.size() == kLastReason + 1);

// The enum's bytes as an int: a C++ load of an out-of-range enum value would be undefined.
// (Cyclone 0.10 should already drop samples whose enum values exceed the IDL's; belt and braces.)
template <class CEnum>
int raw_value(const CEnum& value) {
  static_assert(sizeof(CEnum) == sizeof(int));
  int raw = 0;
  std::memcpy(&raw, &value, sizeof raw);
  return raw;
}

derail_AlertLevel to_dds_level(monitor::AlertLevel level) {
  const int value = static_cast<int>(level);
  return value <= 3 ? static_cast<derail_AlertLevel>(value) : derail_ALERT_CRITICAL;
}
monitor::AlertLevel to_can_level(const derail_AlertLevel& level) {
  const int value = raw_value(level);
  return value >= 0 && value <= 3 ? static_cast<monitor::AlertLevel>(value) : monitor::AlertLevel::critical;
}
derail_AlertReason to_dds_reason(monitor::AlertReason reason) {
  const int value = static_cast<int>(reason);
  return value <= kLastReason ? static_cast<derail_AlertReason>(value) : derail_REASON_DQ_NOW;
}
monitor::AlertReason to_can_reason(const derail_AlertReason& reason) {
  const int value = raw_value(reason);
  return value >= 0 && value <= kLastReason ? static_cast<monitor::AlertReason>(value) : monitor::AlertReason::dq_now;
}
derail_SafeSpeedSource to_dds_source(monitor::SafeSpeedSource source) {
  const int value = static_cast<int>(source);
  return value <= 3 ? static_cast<derail_SafeSpeedSource>(value) : derail_SAFE_SPEED_CURRENT_SPEED;
}
monitor::SafeSpeedSource to_can_source(const derail_SafeSpeedSource& source) {
  const int value = raw_value(source);
  return value >= 0 && value <= 3 ? static_cast<monitor::SafeSpeedSource>(value)
                                  : monitor::SafeSpeedSource::current_speed;
}
}  // namespace

can::RejectReason to_can(const TrackInput& in, CanInputMessages& out) {
  namespace vm = can::vehicle_motion;
  namespace tg = can::track_geometry;
  namespace tp = can::track_preview;
  if (!in_range(in.speed_kmh, vm::kSignals[vm::speed_kmh]) || !in_range(in.accel_mps2, vm::kSignals[vm::accel_mps2]) ||
      !in_range(in.curvature_per_m, tg::kSignals[tg::curvature_per_m]) ||
      !in_range(in.cant_mm, tg::kSignals[tg::cant_mm]) ||
      !in_range(in.preview_distance_m, tp::kSignals[tp::distance_m]) ||
      !in_range(in.preview_curvature_per_m, tp::kSignals[tp::curvature_per_m]) ||
      !in_range(in.preview_cant_mm, tp::kSignals[tp::cant_mm])) {
    return can::RejectReason::signal_out_of_range;
  }
  const std::uint8_t counter = alive_counter(in.sequence_number);
  out.motion = {.speed_kmh = in.speed_kmh, .accel_mps2 = in.accel_mps2, .valid = in.speed_valid, .counter = counter};
  out.geometry = {
      .curvature_per_m = in.curvature_per_m, .cant_mm = in.cant_mm, .valid = in.geometry_valid, .counter = counter};
  out.preview = {.distance_m = in.preview_distance_m,
                 .curvature_per_m = in.preview_curvature_per_m,
                 .cant_mm = in.preview_cant_mm,
                 .counter = counter};
  out.preview_valid = in.preview_valid;
  out.quality = {.quality_class = in.quality_class, .counter = counter};  // any byte: the monitor judges it
  out.quality_valid = in.quality_valid;
  return can::RejectReason::none;
}

TrackInput to_dds(const CanInputMessages& in, InputStamp stamp) {
  return {.sequence_number = stamp.sequence_number,
          .time_ns = stamp.time_ns,
          .speed_kmh = in.motion.speed_kmh,
          .accel_mps2 = in.motion.accel_mps2,
          .speed_valid = in.motion.valid,
          .curvature_per_m = in.geometry.curvature_per_m,
          .cant_mm = in.geometry.cant_mm,
          .geometry_valid = in.geometry.valid,
          .preview_distance_m = in.preview.distance_m,
          .preview_curvature_per_m = in.preview.curvature_per_m,
          .preview_cant_mm = in.preview.cant_mm,
          .preview_valid = in.preview_valid,
          .quality_class = in.quality.quality_class,
          .quality_valid = in.quality_valid};
}

DerailmentStatus to_dds(const CanStatusMessages& in, OutputStamp stamp) {
  const can::DerailmentStatus& status = in.status;
  const can::DerailmentWheelsA& wheels_a = in.wheels_a;
  const can::DerailmentWheelsB& wheels_b = in.wheels_b;
  const can::AxleForces& axles = in.axles;
  DerailmentStatus out{};
  out.sequence_number = stamp.sequence_number;
  out.time_ns = stamp.time_ns;
  out.level = to_dds_level(status.level);
  out.dq_max = status.dq_max;
  out.wheel = status.wheel;
  out.flags = status.flags;
  out.dq_limit = status.dq_limit;
  for (std::size_t i = 0; i < 4; ++i) {
    out.dq[i] = wheels_a.dq[i];      // 1L 1R 2L 2R
    out.dq[i + 4] = wheels_b.dq[i];  // 3L 3R 4L 4R
    out.sum_y_kn[i] = axles.sum_y_kN[i];
  }
  out.criteria_exceeded = in.criteria_a.exceeded;
  out.wheel_dq_2m = in.criteria_a.wheel_dq_2m;
  out.wheel_dq_sustained = in.criteria_a.wheel_dq_sustained;
  out.wheel_lv_5ft = in.criteria_a.wheel_lv_5ft;
  out.truck_side_lv_5ft = in.criteria_a.truck_side_lv_5ft;
  out.track_shift_kn = in.criteria_b.track_shift_kN;
  out.axle_lateral_ratio = in.criteria_b.axle_lateral_ratio;
  out.wheel_unloading_5ft = in.criteria_b.wheel_unloading_5ft;
  out.weinstock_sum = in.criteria_b.weinstock_sum;
  out.unloading_max = in.criteria_b.unloading_max;
  out.caution_dq = in.limits.caution_dq;
  out.warning_dq = in.limits.warning_dq;
  out.critical_dq = in.limits.critical_dq;
  out.wheel_nadal_limit = in.limits.wheel_nadal;
  out.weinstock_limit = in.limits.weinstock_limit;
  out.track_shift_limit_kn = in.limits.track_shift_kN;
  out.track_quality = in.quality.quality_class;
  out.track_quality_from_bus = in.quality.from_bus;
  out.track_quality_not_held = in.quality.not_held;
  out.track_quality_not_held_frames = in.quality.not_held_frames;
  return out;
}

DerailmentAlert to_dds(const can::DerailmentAlert& alert, OutputStamp stamp) {
  return {.sequence_number = stamp.sequence_number,
          .time_ns = stamp.time_ns,
          .level = to_dds_level(alert.level),
          .dq = alert.dq,
          .wheel = alert.wheel,
          .reason = to_dds_reason(alert.reason),
          .time_to_limit_s = alert.time_to_limit_s.value_or(-1.0),
          .safe_speed_kmh = alert.safe_speed_kmh,
          .safe_speed_source = to_dds_source(alert.safe_speed_source)};
}

MonitorHealth to_dds(const can::MonitorHealth& health, HealthExtras extras, OutputStamp stamp) {
  return {.sequence_number = stamp.sequence_number,
          .time_ns = stamp.time_ns,
          .overruns = health.overruns,
          .cycle_p50_us = extras.cycle_p50_us,
          .cycle_p99_us = extras.cycle_p99_us,
          .cycle_max_us = health.cycle_max_us,
          .rejected_frames = health.rejected_frames,
          .dds_input_lost = extras.dds_input_lost,
          .fault = static_cast<std::uint8_t>(health.fault)};
}

CanStatusMessages to_can(const DerailmentStatus& in) {
  CanStatusMessages out;
  const std::uint8_t counter = alive_counter(in.sequence_number);
  out.status = {.level = to_can_level(in.level),
                .dq_max = in.dq_max,
                .wheel = in.wheel,
                .flags = in.flags,
                .dq_limit = in.dq_limit,
                .counter = counter};
  for (std::size_t i = 0; i < 4; ++i) {
    out.wheels_a.dq[i] = in.dq[i];
    out.wheels_b.dq[i] = in.dq[i + 4];
    out.axles.sum_y_kN[i] = in.sum_y_kn[i];
  }
  out.wheels_a.counter = counter;
  out.wheels_b.counter = counter;
  out.axles.counter = counter;
  out.criteria_a = {.exceeded = in.criteria_exceeded,
                    .wheel_dq_2m = in.wheel_dq_2m,
                    .wheel_dq_sustained = in.wheel_dq_sustained,
                    .wheel_lv_5ft = in.wheel_lv_5ft,
                    .truck_side_lv_5ft = in.truck_side_lv_5ft,
                    .counter = counter};
  out.criteria_b = {.track_shift_kN = in.track_shift_kn,
                    .axle_lateral_ratio = in.axle_lateral_ratio,
                    .wheel_unloading_5ft = in.wheel_unloading_5ft,
                    .weinstock_sum = in.weinstock_sum,
                    .unloading_max = in.unloading_max,
                    .counter = counter};
  out.limits = {.caution_dq = in.caution_dq,
                .warning_dq = in.warning_dq,
                .critical_dq = in.critical_dq,
                .wheel_nadal = in.wheel_nadal_limit,
                .weinstock_limit = in.weinstock_limit,
                .track_shift_kN = in.track_shift_limit_kn,
                .counter = counter};
  out.quality = {.quality_class = in.track_quality,
                 .from_bus = in.track_quality_from_bus,
                 .not_held = in.track_quality_not_held,
                 .not_held_frames = in.track_quality_not_held_frames,
                 .counter = counter};
  return out;
}

can::DerailmentAlert to_can(const DerailmentAlert& in) {
  can::DerailmentAlert out;
  out.level = to_can_level(in.level);
  out.dq = in.dq;
  out.wheel = in.wheel;
  out.reason = to_can_reason(in.reason);
  // Negative (or NaN) = none.
  if (in.time_to_limit_s >= 0) out.time_to_limit_s = in.time_to_limit_s;
  out.safe_speed_kmh = in.safe_speed_kmh;
  out.safe_speed_source = to_can_source(in.safe_speed_source);
  out.counter = alive_counter(in.sequence_number);
  return out;
}

can::MonitorHealth to_can(const MonitorHealth& in) {
  return {.overruns = in.overruns,
          .cycle_max_us = in.cycle_max_us,
          .rejected_frames = in.rejected_frames,
          .counter = alive_counter(in.sequence_number),
          .fault = static_cast<monitor::MonitorFault>(in.fault)};
}

derail_AlertLevel to_dds(monitor::AlertLevel level) { return to_dds_level(level); }
derail_AlertReason to_dds(monitor::AlertReason reason) { return to_dds_reason(reason); }
derail_SafeSpeedSource to_dds(monitor::SafeSpeedSource source) { return to_dds_source(source); }

}  // namespace derail::dds
