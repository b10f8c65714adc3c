#include "derail/monitor/can_output_schedule.hpp"

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"

namespace derail::monitor {
namespace {

constexpr std::int64_t kSecond_ns = 1'000'000'000;

bool within(std::int64_t now, std::int64_t then, std::int64_t span) { return then >= 0 && now - then < span; }

void push(TickFrames& out, const can::CanFrame& f) { out.frame[static_cast<unsigned>(out.count++)] = f; }

}  // namespace

void CanOutputSchedule::frames(const TickReport& r, TickFrames& out) {
  out.count = 0;
  add_status(r, out);
  add_alert(r, out);
  add_health(r, out);
  add_limits(r, out);
  add_quality(r, out);
}

void CanOutputSchedule::add_status(const TickReport& r, TickFrames& out) {
  can::DerailmentStatus s;
  s.level = r.alert.level;
  s.dq_max = r.dq_processed_max;
  s.wheel = wheel_code(r.dq_wheel);
  s.flags = r.flags;
  s.dq_limit = r.alert.dq_limit_in_force;
  std::array<double, model::kWheelsets> sum_y_kN{};
  for (unsigned i = 0; i < static_cast<unsigned>(model::kWheelsets); ++i) sum_y_kN[i] = r.wheelset_sum_y_N[i] * 1e-3;
  const CriteriaResult& crit = r.criteria;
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
  cb.unloading_max = r.unloading_max;
  for (const auto& f : outputs_.status(s, r.wheel_dq, sum_y_kN, ca, cb)) push(out, f);
}

void CanOutputSchedule::add_alert(const TickReport& r, TickFrames& out) {
  if (!r.alert_due) return;
  can::DerailmentAlert a;
  a.level = r.alert.level;
  a.dq = r.alert.value;
  a.wheel = wheel_code(r.alert.wheel);
  a.reason = r.alert.reason;
  a.time_to_limit_s = r.alert.time_to_limit_s;
  a.safe_speed_kmh = r.safe_speed_kmh;
  a.safe_speed_source = r.safe_speed_source;
  push(out, outputs_.alert(a));
}

void CanOutputSchedule::add_health(const TickReport& r, TickFrames& out) {
  if (!r.health_due) return;
  can::MonitorHealth h;
  h.rejected_frames = static_cast<std::uint32_t>(r.inputs_rejected);
  h.overruns = r.overruns;
  h.cycle_max_us = r.cycle_max_us;
  h.fault = r.fault;
  push(out, outputs_.health(h));
}

// At the first tick, every second and whenever one changes as the bus shows it (at the signals'
// resolution: the live Nadal limits move by far less every tick).
void CanOutputSchedule::add_limits(const TickReport& r, TickFrames& out) {
  can::DerailmentLimits l;
  l.caution_dq = r.caution_dq;
  l.warning_dq = r.warning_dq;
  l.critical_dq = r.critical_dq;
  l.wheel_nadal = r.criteria.wheel_nadal_min;
  l.weinstock_limit = r.criteria.weinstock_limit_min;
  l.track_shift_kN = r.criteria.track_shift_limit_kN;
  const can::CanFrame shown = can::encode(l).frame;  // counter 0 in both: payloads compared
  if (shown == last_limits_shown_ && within(r.time_ns, last_limits_ns_, kSecond_ns)) return;
  push(out, outputs_.limits(l));
  last_limits_shown_ = shown;
  last_limits_ns_ = r.time_ns;
}

// At the first tick, every second and on every change (of the class, where it came from, whether
// it is held, or the count of classes not held as QF_NotHeldFrames shows it: saturated). Compared
// as values, not encoded every tick.
void CanOutputSchedule::add_quality(const TickReport& r, TickFrames& out) {
  can::TrackQualityInForce q;
  q.quality_class = r.quality;
  q.from_bus = r.quality_from_bus;
  q.not_held = r.quality_not_held;
  constexpr auto kMaxShown = static_cast<std::uint64_t>(
      can::track_quality_in_force::kSignals[can::track_quality_in_force::not_held_frames].max);
  q.not_held_frames =
      static_cast<std::uint32_t>(r.quality_not_held_frames < kMaxShown ? r.quality_not_held_frames : kMaxShown);
  if (q == last_quality_shown_ && within(r.time_ns, last_quality_ns_, kSecond_ns)) return;
  push(out, outputs_.quality(q));
  last_quality_shown_ = q;
  last_quality_ns_ = r.time_ns;
}

}  // namespace derail::monitor
