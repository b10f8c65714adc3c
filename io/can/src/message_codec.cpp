#include "derail/can/message_codec.hpp"

#include <cmath>

#include "derail/can/frame_set.hpp"

namespace derail::can {

namespace {

// Per message: its id and the mapping between the typed struct and physical values in table
// order. from_values() adds checks a DBC range cannot express; false means out of range.
template <class Msg>
struct Mapping;

// Folded into an EncodeResult when the typed layer has to replace a value.
struct Adjust {
  EncodeStatus status = EncodeStatus::ok;
  std::uint8_t count = 0;
  void note(EncodeStatus s) {
    if (s == EncodeStatus::ok) return;
    status = worst(status, s);
    ++count;
  }
};

constexpr bool is_wheel_code(std::uint8_t wheel) { return wheel < kWheelCount || wheel == kNoWheel; }

std::uint8_t encodable_wheel(std::uint8_t wheel, Adjust& adjust) {
  if (is_wheel_code(wheel)) return wheel;
  adjust.note(EncodeStatus::clamped);
  return kNoWheel;
}

template <>
struct Mapping<VehicleMotion> {
  static constexpr MessageId id = MessageId::vehicle_motion;
  static PhysicalValues to_values(const VehicleMotion& m, Adjust&) {
    using namespace vehicle_motion;
    PhysicalValues v{};
    v[speed_kmh] = m.speed_kmh;
    v[accel_mps2] = m.accel_mps2;
    v[valid] = m.valid ? 1.0 : 0.0;
    return v;
  }
  static bool from_values(const PhysicalValues& v, VehicleMotion& m) {
    using namespace vehicle_motion;
    m.speed_kmh = v[speed_kmh];
    m.accel_mps2 = v[accel_mps2];
    m.valid = v[valid] != 0.0;
    return true;
  }
};

template <>
struct Mapping<TrackGeometry> {
  static constexpr MessageId id = MessageId::track_geometry;
  static PhysicalValues to_values(const TrackGeometry& m, Adjust&) {
    using namespace track_geometry;
    PhysicalValues v{};
    v[curvature_per_m] = m.curvature_per_m;
    v[cant_mm] = m.cant_mm;
    v[valid] = m.valid ? 1.0 : 0.0;
    return v;
  }
  static bool from_values(const PhysicalValues& v, TrackGeometry& m) {
    using namespace track_geometry;
    m.curvature_per_m = v[curvature_per_m];
    m.cant_mm = v[cant_mm];
    m.valid = v[valid] != 0.0;
    return true;
  }
};

template <>
struct Mapping<TrackPreview> {
  static constexpr MessageId id = MessageId::track_preview;
  static PhysicalValues to_values(const TrackPreview& m, Adjust&) {
    using namespace track_preview;
    PhysicalValues v{};
    v[distance_m] = m.distance_m;
    v[curvature_per_m] = m.curvature_per_m;
    v[cant_mm] = m.cant_mm;
    return v;
  }
  static bool from_values(const PhysicalValues& v, TrackPreview& m) {
    using namespace track_preview;
    m.distance_m = v[distance_m];
    m.curvature_per_m = v[curvature_per_m];
    m.cant_mm = v[cant_mm];
    return true;
  }
};

template <>
struct Mapping<TrackQuality> {
  static constexpr MessageId id = MessageId::track_quality;
  static PhysicalValues to_values(const TrackQuality& m, Adjust&) {
    using namespace track_quality;
    PhysicalValues v{};
    v[quality_class] = m.quality_class;
    return v;
  }
  // Every byte is taken: whether it names a class the monitor can use is the monitor's to judge
  // (an input error it reports, not a frame it drops).
  static bool from_values(const PhysicalValues& v, TrackQuality& m) {
    using namespace track_quality;
    m.quality_class = static_cast<std::uint8_t>(v[quality_class]);
    return true;
  }
};

template <>
struct Mapping<DerailmentStatus> {
  static constexpr MessageId id = MessageId::derailment_status;
  static PhysicalValues to_values(const DerailmentStatus& m, Adjust& adjust) {
    using namespace derailment_status;
    PhysicalValues v{};
    v[level] = static_cast<double>(m.level);
    v[dq_max] = m.dq_max;
    v[wheel] = encodable_wheel(m.wheel, adjust);
    v[flags] = m.flags;
    v[dq_limit] = m.dq_limit;
    return v;
  }
  static bool from_values(const PhysicalValues& v, DerailmentStatus& m) {
    using namespace derailment_status;
    m.level = static_cast<monitor::AlertLevel>(static_cast<std::uint8_t>(v[level]));
    m.dq_max = v[dq_max];
    m.wheel = static_cast<std::uint8_t>(v[wheel]);
    m.flags = static_cast<std::uint16_t>(v[flags]);
    m.dq_limit = v[dq_limit];
    return is_wheel_code(m.wheel);
  }
};

template <class Wheels, MessageId Id>
struct WheelsMapping {
  static constexpr MessageId id = Id;
  // Signals 2..5 are the four wheels in order (both WA and WB tables).
  static PhysicalValues to_values(const Wheels& m, Adjust&) {
    PhysicalValues v{};
    for (std::size_t i = 0; i < m.dq.size(); ++i) v[2 + i] = m.dq[i];
    return v;
  }
  static bool from_values(const PhysicalValues& v, Wheels& m) {
    for (std::size_t i = 0; i < m.dq.size(); ++i) m.dq[i] = v[2 + i];
    return true;
  }
};
static_assert(derailment_wheels_a::dq_1l == 2 && derailment_wheels_a::dq_2r == 5);
static_assert(derailment_wheels_b::dq_3l == 2 && derailment_wheels_b::dq_4r == 5);

template <>
struct Mapping<DerailmentWheelsA> : WheelsMapping<DerailmentWheelsA, MessageId::derailment_wheels_a> {};
template <>
struct Mapping<DerailmentWheelsB> : WheelsMapping<DerailmentWheelsB, MessageId::derailment_wheels_b> {};

template <>
struct Mapping<AxleForces> {
  static constexpr MessageId id = MessageId::axle_forces;
  static PhysicalValues to_values(const AxleForces& m, Adjust&) {
    using namespace axle_forces;
    PhysicalValues v{};
    for (std::size_t i = 0; i < m.sum_y_kN.size(); ++i) v[sum_y1_kN + i] = m.sum_y_kN[i];
    return v;
  }
  static bool from_values(const PhysicalValues& v, AxleForces& m) {
    using namespace axle_forces;
    for (std::size_t i = 0; i < m.sum_y_kN.size(); ++i) m.sum_y_kN[i] = v[sum_y1_kN + i];
    return true;
  }
};
static_assert(axle_forces::sum_y4_kN == axle_forces::sum_y1_kN + 3);

template <>
struct Mapping<DerailmentCriteriaA> {
  static constexpr MessageId id = MessageId::derailment_criteria_a;
  static PhysicalValues to_values(const DerailmentCriteriaA& m, Adjust&) {
    using namespace derailment_criteria_a;
    PhysicalValues v{};
    v[exceeded] = m.exceeded;
    v[wheel_dq_2m] = m.wheel_dq_2m;
    v[wheel_dq_sustained] = m.wheel_dq_sustained;
    v[wheel_lv_5ft] = m.wheel_lv_5ft;
    v[truck_side_lv_5ft] = m.truck_side_lv_5ft;
    return v;
  }
  static bool from_values(const PhysicalValues& v, DerailmentCriteriaA& m) {
    using namespace derailment_criteria_a;
    m.exceeded = static_cast<std::uint8_t>(v[exceeded]);
    m.wheel_dq_2m = v[wheel_dq_2m];
    m.wheel_dq_sustained = v[wheel_dq_sustained];
    m.wheel_lv_5ft = v[wheel_lv_5ft];
    m.truck_side_lv_5ft = v[truck_side_lv_5ft];
    return true;
  }
};

template <>
struct Mapping<DerailmentCriteriaB> {
  static constexpr MessageId id = MessageId::derailment_criteria_b;
  static PhysicalValues to_values(const DerailmentCriteriaB& m, Adjust&) {
    using namespace derailment_criteria_b;
    PhysicalValues v{};
    v[track_shift_kN] = m.track_shift_kN;
    v[axle_lateral_ratio] = m.axle_lateral_ratio;
    v[wheel_unloading_5ft] = m.wheel_unloading_5ft;
    v[weinstock_sum] = m.weinstock_sum;
    v[unloading_max] = m.unloading_max;
    return v;
  }
  static bool from_values(const PhysicalValues& v, DerailmentCriteriaB& m) {
    using namespace derailment_criteria_b;
    m.track_shift_kN = v[track_shift_kN];
    m.axle_lateral_ratio = v[axle_lateral_ratio];
    m.wheel_unloading_5ft = v[wheel_unloading_5ft];
    m.weinstock_sum = v[weinstock_sum];
    m.unloading_max = v[unloading_max];
    return true;
  }
};

template <>
struct Mapping<DerailmentLimits> {
  static constexpr MessageId id = MessageId::derailment_limits;
  static PhysicalValues to_values(const DerailmentLimits& m, Adjust&) {
    using namespace derailment_limits;
    PhysicalValues v{};
    v[caution_dq] = m.caution_dq;
    v[warning_dq] = m.warning_dq;
    v[critical_dq] = m.critical_dq;
    v[wheel_nadal] = m.wheel_nadal;
    v[weinstock_limit] = m.weinstock_limit;
    v[track_shift_kN] = m.track_shift_kN;
    return v;
  }
  static bool from_values(const PhysicalValues& v, DerailmentLimits& m) {
    using namespace derailment_limits;
    m.caution_dq = v[caution_dq];
    m.warning_dq = v[warning_dq];
    m.critical_dq = v[critical_dq];
    m.wheel_nadal = v[wheel_nadal];
    m.weinstock_limit = v[weinstock_limit];
    m.track_shift_kN = v[track_shift_kN];
    return true;
  }
};

template <>
struct Mapping<DerailmentAlert> {
  static constexpr MessageId id = MessageId::derailment_alert;
  // Largest real time to limit; raw 255 (25.5 s) is reserved for "none".
  static constexpr double kMaxTimeToLimitS = 25.4;
  static PhysicalValues to_values(const DerailmentAlert& m, Adjust& adjust) {
    using namespace derailment_alert;
    const SignalDescriptor& ttl = kSignals[time_to_limit_s];
    PhysicalValues v{};
    v[level] = static_cast<double>(m.level);
    v[dq] = m.dq;
    v[wheel] = encodable_wheel(m.wheel, adjust);
    v[reason] = static_cast<double>(m.reason);
    if (!m.time_to_limit_s) {
      v[time_to_limit_s] = static_cast<double>(kTimeToLimitNoneRaw) * ttl.factor;
    } else if (*m.time_to_limit_s > kMaxTimeToLimitS) {
      if (*m.time_to_limit_s > kMaxTimeToLimitS + 0.5 * ttl.factor) adjust.note(EncodeStatus::clamped);
      v[time_to_limit_s] = kMaxTimeToLimitS;
    } else {
      v[time_to_limit_s] = *m.time_to_limit_s;  // NaN and negatives: the generic codec reports
    }
    v[safe_speed_kmh] = m.safe_speed_kmh;
    v[safe_speed_source] = static_cast<double>(m.safe_speed_source);
    return v;
  }
  static bool from_values(const PhysicalValues& v, DerailmentAlert& m) {
    using namespace derailment_alert;
    const SignalDescriptor& ttl = kSignals[time_to_limit_s];
    m.level = static_cast<monitor::AlertLevel>(static_cast<std::uint8_t>(v[level]));
    m.dq = v[dq];
    m.wheel = static_cast<std::uint8_t>(v[wheel]);
    m.reason = static_cast<monitor::AlertReason>(static_cast<std::uint8_t>(v[reason]));
    const auto ttl_raw = static_cast<std::int64_t>(std::round(v[time_to_limit_s] / ttl.factor));
    if (ttl_raw == kTimeToLimitNoneRaw) {
      m.time_to_limit_s.reset();
    } else {
      m.time_to_limit_s = v[time_to_limit_s];
    }
    m.safe_speed_kmh = v[safe_speed_kmh];
    m.safe_speed_source = static_cast<monitor::SafeSpeedSource>(static_cast<std::uint8_t>(v[safe_speed_source]));
    return is_wheel_code(m.wheel);
  }
};

template <>
struct Mapping<MonitorHealth> {
  static constexpr MessageId id = MessageId::monitor_health;
  static PhysicalValues to_values(const MonitorHealth& m, Adjust&) {
    using namespace monitor_health;
    PhysicalValues v{};
    v[fault] = static_cast<double>(m.fault);
    v[overruns] = m.overruns;
    v[cycle_max_us] = m.cycle_max_us;
    v[rejected_frames] = m.rejected_frames;
    return v;
  }
  static bool from_values(const PhysicalValues& v, MonitorHealth& m) {
    using namespace monitor_health;
    m.fault = static_cast<monitor::MonitorFault>(static_cast<std::uint8_t>(v[fault]));
    m.overruns = static_cast<std::uint32_t>(v[overruns]);
    m.cycle_max_us = static_cast<std::uint32_t>(v[cycle_max_us]);
    m.rejected_frames = static_cast<std::uint32_t>(v[rejected_frames]);
    return m.fault <= monitor::MonitorFault::configuration_rejected;
  }
};

template <>
struct Mapping<TrackQualityInForce> {
  static constexpr MessageId id = MessageId::track_quality_in_force;
  static PhysicalValues to_values(const TrackQualityInForce& m, Adjust&) {
    using namespace track_quality_in_force;
    PhysicalValues v{};
    v[from_bus] = m.from_bus ? 1.0 : 0.0;
    v[not_held] = m.not_held ? 1.0 : 0.0;
    v[quality_class] = m.quality_class;
    v[not_held_frames] = m.not_held_frames;
    return v;
  }
  static bool from_values(const PhysicalValues& v, TrackQualityInForce& m) {
    using namespace track_quality_in_force;
    m.from_bus = v[from_bus] != 0.0;
    m.not_held = v[not_held] != 0.0;
    m.quality_class = static_cast<std::uint8_t>(v[quality_class]);
    m.not_held_frames = static_cast<std::uint32_t>(v[not_held_frames]);
    return true;
  }
};

template <class Msg>
EncodeResult encode_typed(const Msg& msg) {
  Adjust adjust;
  const PhysicalValues values = Mapping<Msg>::to_values(msg, adjust);
  EncodeResult result = encode_frame(message(Mapping<Msg>::id), values, msg.counter);
  result.status = worst(result.status, adjust.status);
  result.clamped_signals = static_cast<std::uint8_t>(result.clamped_signals + adjust.count);
  return result;
}

template <class Msg>
DecodeResult decode_typed(const CanFrame& frame, E2eReceiver& receiver, Msg& out) {
  PhysicalValues values{};
  std::uint8_t counter = 0;
  RejectReason reason = decode_frame(message(Mapping<Msg>::id), frame, values, counter);
  Msg decoded{};  // built aside so that `out` changes only on acceptance
  if (reason == RejectReason::none && !Mapping<Msg>::from_values(values, decoded)) {
    reason = RejectReason::signal_out_of_range;
  }
  CounterCheck sequence;
  if (reason == RejectReason::none) {
    sequence = receiver.check(counter);
    reason = sequence.reason;
  }
  if (reason != RejectReason::none) {
    receiver.reject(reason, counter);
    return {reason, 0};
  }
  decoded.counter = counter;
  receiver.accept(counter, sequence.lost_frames);
  out = decoded;
  return {RejectReason::none, sequence.lost_frames};
}

}  // namespace

EncodeResult encode(const VehicleMotion& msg) { return encode_typed(msg); }
EncodeResult encode(const TrackGeometry& msg) { return encode_typed(msg); }
EncodeResult encode(const TrackPreview& msg) { return encode_typed(msg); }
EncodeResult encode(const TrackQuality& msg) { return encode_typed(msg); }
EncodeResult encode(const DerailmentStatus& msg) { return encode_typed(msg); }
EncodeResult encode(const DerailmentWheelsA& msg) { return encode_typed(msg); }
EncodeResult encode(const DerailmentWheelsB& msg) { return encode_typed(msg); }
EncodeResult encode(const AxleForces& msg) { return encode_typed(msg); }
EncodeResult encode(const DerailmentCriteriaA& msg) { return encode_typed(msg); }
EncodeResult encode(const DerailmentCriteriaB& msg) { return encode_typed(msg); }
EncodeResult encode(const DerailmentLimits& msg) { return encode_typed(msg); }
EncodeResult encode(const DerailmentAlert& msg) { return encode_typed(msg); }
EncodeResult encode(const MonitorHealth& msg) { return encode_typed(msg); }
EncodeResult encode(const TrackQualityInForce& msg) { return encode_typed(msg); }

DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, VehicleMotion& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackGeometry& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackPreview& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackQuality& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentStatus& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentWheelsA& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentWheelsB& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, AxleForces& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentCriteriaA& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentCriteriaB& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentLimits& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentAlert& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, MonitorHealth& out) {
  return decode_typed(frame, receiver, out);
}
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackQualityInForce& out) {
  return decode_typed(frame, receiver, out);
}

}  // namespace derail::can
