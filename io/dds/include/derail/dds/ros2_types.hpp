#pragma once
// The derail samples under ROS 2 names (Naming::ros2): the types idlc generates from the IDL that
// rosidl translates io/ros2/derail_msgs/msg to (io/ros2/idl), each bound to its native type with
// the one field list that converts both ways, and its descriptor under the type name a ROS 2 peer
// uses ("derail_msgs::msg::dds_::Name_", as rmw_cyclonedds names a message's DDS type).
#include <algorithm>
#include <iterator>
#include <type_traits>

#include "derail/dds/topic_types.hpp"
#include "derail_msgs/msg/ChannelCheck.h"  // generated
#include "derail_msgs/msg/DerailmentAlert.h"
#include "derail_msgs/msg/DerailmentStatus.h"
#include "derail_msgs/msg/MonitorHealth.h"
#include "derail_msgs/msg/TrackInput.h"

namespace derail::dds {

namespace detail {

// The generated descriptor under another type name; everything else (ops, keys, type information)
// is the generated one.
dds_topic_descriptor_t renamed_descriptor(const dds_topic_descriptor_t& generated, const char* type_name);

// One field: the same value, an enum to its uint8 code and back (the numbering is the same: the
// messages' constants are checked against the IDL's enums in ros2_types.cpp).
template <class To, class From>
void assign(To& to, const From& from) {
  if constexpr (std::is_array_v<To>)
    std::copy(std::begin(from), std::end(from), std::begin(to));
  else
    to = static_cast<To>(from);
}

}  // namespace detail

// Ros2Of<Native>: Type, the ROS 2 sample; descriptor(), under the ROS 2 type name; copy(from, to),
// every field in the IDL's order, from native to ROS 2 or back.
template <class Native>
struct Ros2Of;

template <>
struct Ros2Of<TrackInput> {
  using Type = ::derail_msgs_msg_TrackInput;
  static const dds_topic_descriptor_t* descriptor();
  template <class From, class To>
  static void copy(const From& f, To& t) {
    using detail::assign;
    assign(t.sequence_number, f.sequence_number), assign(t.time_ns, f.time_ns);
    assign(t.speed_kmh, f.speed_kmh), assign(t.accel_mps2, f.accel_mps2), assign(t.speed_valid, f.speed_valid);
    assign(t.curvature_per_m, f.curvature_per_m), assign(t.cant_mm, f.cant_mm);
    assign(t.geometry_valid, f.geometry_valid);
    assign(t.preview_distance_m, f.preview_distance_m), assign(t.preview_curvature_per_m, f.preview_curvature_per_m);
    assign(t.preview_cant_mm, f.preview_cant_mm), assign(t.preview_valid, f.preview_valid);
    assign(t.quality_class, f.quality_class), assign(t.quality_valid, f.quality_valid);
  }
};

template <>
struct Ros2Of<DerailmentStatus> {
  using Type = ::derail_msgs_msg_DerailmentStatus;
  static const dds_topic_descriptor_t* descriptor();
  template <class From, class To>
  static void copy(const From& f, To& t) {
    using detail::assign;
    assign(t.sequence_number, f.sequence_number), assign(t.time_ns, f.time_ns), assign(t.level, f.level);
    assign(t.dq_max, f.dq_max), assign(t.wheel, f.wheel), assign(t.flags, f.flags), assign(t.dq_limit, f.dq_limit);
    assign(t.dq, f.dq), assign(t.sum_y_kn, f.sum_y_kn);
    assign(t.criteria_exceeded, f.criteria_exceeded), assign(t.wheel_dq_2m, f.wheel_dq_2m);
    assign(t.wheel_dq_sustained, f.wheel_dq_sustained), assign(t.wheel_lv_5ft, f.wheel_lv_5ft);
    assign(t.truck_side_lv_5ft, f.truck_side_lv_5ft), assign(t.track_shift_kn, f.track_shift_kn);
    assign(t.axle_lateral_ratio, f.axle_lateral_ratio), assign(t.wheel_unloading_5ft, f.wheel_unloading_5ft);
    assign(t.weinstock_sum, f.weinstock_sum), assign(t.unloading_max, f.unloading_max);
    assign(t.caution_dq, f.caution_dq), assign(t.warning_dq, f.warning_dq), assign(t.critical_dq, f.critical_dq);
    assign(t.wheel_nadal_limit, f.wheel_nadal_limit), assign(t.weinstock_limit, f.weinstock_limit);
    assign(t.track_shift_limit_kn, f.track_shift_limit_kn);
    assign(t.track_quality, f.track_quality), assign(t.track_quality_from_bus, f.track_quality_from_bus);
    assign(t.track_quality_not_held, f.track_quality_not_held);
    assign(t.track_quality_not_held_frames, f.track_quality_not_held_frames);
  }
};

template <>
struct Ros2Of<DerailmentAlert> {
  using Type = ::derail_msgs_msg_DerailmentAlert;
  static const dds_topic_descriptor_t* descriptor();
  template <class From, class To>
  static void copy(const From& f, To& t) {
    using detail::assign;
    assign(t.sequence_number, f.sequence_number), assign(t.time_ns, f.time_ns), assign(t.level, f.level);
    assign(t.dq, f.dq), assign(t.wheel, f.wheel), assign(t.reason, f.reason);
    assign(t.time_to_limit_s, f.time_to_limit_s), assign(t.safe_speed_kmh, f.safe_speed_kmh);
    assign(t.safe_speed_source, f.safe_speed_source);
  }
};

template <>
struct Ros2Of<MonitorHealth> {
  using Type = ::derail_msgs_msg_MonitorHealth;
  static const dds_topic_descriptor_t* descriptor();
  template <class From, class To>
  static void copy(const From& f, To& t) {
    using detail::assign;
    assign(t.sequence_number, f.sequence_number), assign(t.time_ns, f.time_ns), assign(t.overruns, f.overruns);
    assign(t.cycle_p50_us, f.cycle_p50_us), assign(t.cycle_p99_us, f.cycle_p99_us);
    assign(t.cycle_max_us, f.cycle_max_us), assign(t.rejected_frames, f.rejected_frames);
    assign(t.dds_input_lost, f.dds_input_lost), assign(t.fault, f.fault);
  }
};

template <>
struct Ros2Of<ChannelCheck> {
  using Type = ::derail_msgs_msg_ChannelCheck;
  static const dds_topic_descriptor_t* descriptor();
  template <class From, class To>
  static void copy(const From& f, To& t) {
    using detail::assign;
    assign(t.tick, f.tick), assign(t.input_count, f.input_count);
    assign(t.previous_input_count, f.previous_input_count), assign(t.inputs_digest, f.inputs_digest);
    assign(t.report_hash, f.report_hash), assign(t.state_hash, f.state_hash);
  }
};

template <class Native>
typename Ros2Of<Native>::Type to_ros2(const Native& native) {
  typename Ros2Of<Native>::Type out{};
  Ros2Of<Native>::copy(native, out);
  return out;
}
template <class Native>
Native from_ros2(const typename Ros2Of<Native>::Type& ros2) {
  Native out{};
  Ros2Of<Native>::copy(ros2, out);
  return out;
}

// The descriptor T travels with under `naming`.
template <class T>
const dds_topic_descriptor_t* descriptor_of(Naming naming) {
  return naming == Naming::ros2 ? Ros2Of<T>::descriptor() : TopicOf<T>::descriptor();
}

}  // namespace derail::dds
