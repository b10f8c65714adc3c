#include "derail/linux_port/dds_samples.hpp"

#include <algorithm>

#include "derail/dds/vocabulary.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/monitor/output_frames.hpp"

namespace derail::linux_port {
namespace {

// QF_NotHeldFrames saturates at 65535, on DDS as on CAN.
constexpr std::uint64_t kMaxNotHeldShown = 65535;

std::uint32_t saturated(std::uint64_t n, std::uint64_t max) { return static_cast<std::uint32_t>(std::min(n, max)); }

// Every output sample starts with its stamp.
template <class Sample>
Sample stamped(DdsStamp stamp) {
  Sample out{};
  out.sequence_number = stamp.sequence_number;
  out.time_ns = stamp.time_ns;
  return out;
}

}  // namespace

monitor::InputSample input_sample(const dds::TrackInput& in) {
  monitor::InputSample s;
  s.motion = monitor::MotionInput{model::kmh_to_mps(in.speed_kmh), in.accel_mps2, in.speed_valid};
  s.geometry = monitor::GeometryInput{in.curvature_per_m, in.cant_mm * 1e-3, in.geometry_valid};
  if (in.preview_valid)
    s.preview =
        monitor::PreviewInputSample{in.preview_distance_m, in.preview_curvature_per_m, in.preview_cant_mm * 1e-3};
  if (in.quality_valid) s.quality = in.quality_class;
  return s;
}

dds::DerailmentStatus status_sample(const monitor::TickReport& r, DdsStamp stamp) {
  auto out = stamped<dds::DerailmentStatus>(stamp);
  out.level = dds::to_dds(r.alert.level);
  out.dq_max = r.dq_processed_max;
  out.wheel = monitor::wheel_code(r.dq_wheel);
  out.flags = r.flags;
  out.dq_limit = r.alert.dq_limit_in_force;
  for (std::size_t i = 0; i < r.wheel_dq.size(); ++i) out.dq[i] = r.wheel_dq[i];
  for (std::size_t i = 0; i < r.wheelset_sum_y_N.size(); ++i) out.sum_y_kn[i] = r.wheelset_sum_y_N[i] * 1e-3;
  const monitor::CriteriaResult& c = r.criteria;
  using monitor::Criterion;
  out.criteria_exceeded = c.exceeded_bits;
  out.wheel_dq_2m = c[Criterion::en14363_wheel_dq].value;
  out.wheel_dq_sustained = c[Criterion::japanese_duration].value;
  out.wheel_lv_5ft = c[Criterion::fra_wheel_lv].value;
  out.truck_side_lv_5ft = c[Criterion::fra_truck_side_lv].value;
  out.track_shift_kn = c[Criterion::en14363_track_shift].value;
  out.axle_lateral_ratio = c[Criterion::fra_axle_lateral].value;
  out.wheel_unloading_5ft = c[Criterion::fra_wheel_unloading].value;
  out.weinstock_sum = c[Criterion::weinstock_axle_sum].value;
  out.unloading_max = r.unloading_max;
  out.caution_dq = r.caution_dq;
  out.warning_dq = r.warning_dq;
  out.critical_dq = r.critical_dq;
  out.wheel_nadal_limit = c.wheel_nadal_min;
  out.weinstock_limit = c.weinstock_limit_min;
  out.track_shift_limit_kn = c.track_shift_limit_kN;
  out.track_quality = r.quality;
  out.track_quality_from_bus = r.quality_from_bus;
  out.track_quality_not_held = r.quality_not_held;
  out.track_quality_not_held_frames = saturated(r.quality_not_held_frames, kMaxNotHeldShown);
  return out;
}

dds::DerailmentAlert alert_sample(const monitor::TickReport& r, DdsStamp stamp) {
  auto out = stamped<dds::DerailmentAlert>(stamp);
  out.level = dds::to_dds(r.alert.level);
  out.dq = r.alert.value;
  out.wheel = monitor::wheel_code(r.alert.wheel);
  out.reason = dds::to_dds(r.alert.reason);
  out.time_to_limit_s = r.alert.time_to_limit_s.value_or(-1.0);
  out.safe_speed_kmh = r.safe_speed_kmh;
  out.safe_speed_source = dds::to_dds(r.safe_speed_source);
  return out;
}

dds::MonitorHealth health_sample(const monitor::TickReport& r, DdsStamp stamp) {
  auto out = stamped<dds::MonitorHealth>(stamp);
  out.overruns = r.overruns;
  out.cycle_max_us = r.cycle_max_us;
  out.rejected_frames = saturated(r.inputs_rejected, UINT32_MAX);
  out.fault = 0;  // a monitor that ticks started without a fault
  return out;
}

dds::ChannelCheck check_sample(const monitor::ChannelCheck& r) {
  return dds::ChannelCheck{.tick = r.tick,
                           .input_count = r.input_count,
                           .previous_input_count = r.previous_input_count,
                           .inputs_digest = r.inputs_digest,
                           .report_hash = r.report_hash,
                           .state_hash = r.state_hash};
}

monitor::ChannelCheck channel_check(const dds::ChannelCheck& s) {
  return monitor::ChannelCheck{.tick = s.tick,
                               .input_count = s.input_count,
                               .previous_input_count = s.previous_input_count,
                               .inputs_digest = s.inputs_digest,
                               .report_hash = s.report_hash,
                               .state_hash = s.state_hash};
}

dds::Topic check_topic(monitor::PairRole role) {
  return role == monitor::PairRole::master ? dds::Topic::channel_check_a : dds::Topic::channel_check_b;
}

}  // namespace derail::linux_port
