#include "derail/can/message_codec.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>

#include "derail/can/frame_set.hpp"

namespace derail::can {

namespace {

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

// The kinds of row of a message's table. A row maps one member of the typed message to one data signal (its index
// in the message's table of frame_set.hpp), both ways: to_value gives the physical value to encode, from_value sets
// the member from a decoded one and says false for a value the message cannot hold (the frame is then rejected as
// out of range: checks a DBC range cannot express).

// A member as it is (a double, a count, a code of an enum); a bool is 1 or 0, and any raw but 0 is true.
template <class Msg, class T>
struct Plain {
  std::size_t signal;
  T Msg::*member;
  double to_value(const Msg& m, const SignalDescriptor&, Adjust&) const {
    if constexpr (std::is_same_v<T, bool>) {
      return m.*member ? 1.0 : 0.0;
    } else {
      return static_cast<double>(m.*member);
    }
  }
  bool from_value(double v, const SignalDescriptor&, Msg& m) const {
    if constexpr (std::is_same_v<T, bool>) {
      m.*member = v != 0.0;
    } else if constexpr (std::is_enum_v<T>) {
      m.*member = static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
    } else {
      m.*member = static_cast<T>(v);
    }
    return true;
  }
};

// An enum whose signal can hold codes beyond its last value: those are rejected.
template <class Msg, class E>
struct CodeUpTo : Plain<Msg, E> {
  E last;
  bool from_value(double v, const SignalDescriptor& s, Msg& m) const {
    Plain<Msg, E>::from_value(v, s, m);
    return m.*this->member <= last;
  }
};

// A wheel index (messages.hpp): one that is not a wheel is sent as kNoWheel (clamped) and rejected when received.
template <class Msg>
struct WheelCode {
  std::size_t signal;
  std::uint8_t Msg::*member;
  double to_value(const Msg& m, const SignalDescriptor&, Adjust& adjust) const {
    const std::uint8_t wheel = m.*member;
    if (is_wheel_code(wheel)) return wheel;
    adjust.note(EncodeStatus::clamped);
    return kNoWheel;
  }
  bool from_value(double v, const SignalDescriptor&, Msg& m) const {
    m.*member = static_cast<std::uint8_t>(v);
    return is_wheel_code(m.*member);
  }
};

// An optional value: none is the raw none_raw; a value above `top` (the largest real one) is sent as top, and
// counts as clamped beyond half a step.
template <class Msg>
struct OptionalRaw {
  std::size_t signal;
  std::optional<double> Msg::*member;
  std::int64_t none_raw;
  double top;
  double to_value(const Msg& m, const SignalDescriptor& s, Adjust& adjust) const {
    const std::optional<double>& x = m.*member;
    if (!x) return static_cast<double>(none_raw) * s.factor;
    if (*x > top) {
      if (*x > top + 0.5 * s.factor) adjust.note(EncodeStatus::clamped);
      return top;
    }
    return *x;  // NaN and negatives: the generic codec reports
  }
  bool from_value(double v, const SignalDescriptor& s, Msg& m) const {
    const auto raw = static_cast<std::int64_t>(std::round(v / s.factor));
    if (raw == none_raw) {
      (m.*member).reset();
    } else {
      m.*member = v;
    }
    return true;
  }
};

// One element of an array member.
template <class Msg, std::size_t N>
struct Element {
  std::size_t signal;
  std::array<double, N> Msg::*member;
  std::size_t index;
  double to_value(const Msg& m, const SignalDescriptor&, Adjust&) const { return (m.*member)[index]; }
  bool from_value(double v, const SignalDescriptor&, Msg& m) const {
    (m.*member)[index] = v;
    return true;
  }
};

template <class Msg, class T>
constexpr Plain<Msg, T> as_is(std::size_t signal, T Msg::*member) {
  return {signal, member};
}
template <class Msg, class E>
constexpr CodeUpTo<Msg, E> code_up_to(std::size_t signal, E Msg::*member, E last) {
  return {{signal, member}, last};
}
template <class Msg>
constexpr WheelCode<Msg> wheel_code(std::size_t signal, std::uint8_t Msg::*member) {
  return {signal, member};
}
template <class Msg>
constexpr OptionalRaw<Msg> optional_raw(std::size_t signal, std::optional<double> Msg::*member, std::int64_t none_raw,
                                        double top) {
  return {signal, member, none_raw, top};
}
template <class Msg, std::size_t N>
constexpr Element<Msg, N> element(std::size_t signal, std::array<double, N> Msg::*member, std::size_t index) {
  return {signal, member, index};
}

// `checker_id`: the id a pair's checker sends the message at (the layout is the master's, at `id`); `id` for every
// message that is not a paired channel's.
template <class... Rows>
struct MessageTable {
  MessageId id;
  std::tuple<Rows...> rows;
  MessageId checker_id;
};
template <class... Rows>
constexpr MessageTable<Rows...> table(MessageId id, Rows... rows) {
  return {id, {rows...}, id};
}
template <class... Rows>
constexpr MessageTable<Rows...> paired_table(MessageId master_id, MessageId checker_id, Rows... rows) {
  return {master_id, {rows...}, checker_id};
}

// A message that is one array of signals, element i in signal first + i (the four wheels or axles of a frame).
template <class Msg, std::size_t N, std::size_t... I>
constexpr auto array_table(MessageId id, std::size_t first, std::array<double, N> Msg::*member,
                           std::index_sequence<I...>) {
  return table(id, element(first + I, member, I)...);
}
template <class Msg, std::size_t N>
constexpr auto array_table(MessageId id, std::size_t first, std::array<double, N> Msg::*member) {
  return array_table(id, first, member, std::make_index_sequence<N>{});
}

// Per message (in the frame set's order): its table, a row per data signal (checked below).
template <class Msg>
constexpr auto kTable = nullptr;

template <>
constexpr auto kTable<VehicleMotion> = table(MessageId::vehicle_motion,
                                             as_is(vehicle_motion::speed_kmh, &VehicleMotion::speed_kmh),
                                             as_is(vehicle_motion::accel_mps2, &VehicleMotion::accel_mps2),
                                             as_is(vehicle_motion::valid, &VehicleMotion::valid));

template <>
constexpr auto kTable<TrackGeometry> = table(MessageId::track_geometry,
                                             as_is(track_geometry::curvature_per_m, &TrackGeometry::curvature_per_m),
                                             as_is(track_geometry::cant_mm, &TrackGeometry::cant_mm),
                                             as_is(track_geometry::valid, &TrackGeometry::valid));

template <>
constexpr auto kTable<TrackPreview> = table(MessageId::track_preview,
                                            as_is(track_preview::distance_m, &TrackPreview::distance_m),
                                            as_is(track_preview::curvature_per_m, &TrackPreview::curvature_per_m),
                                            as_is(track_preview::cant_mm, &TrackPreview::cant_mm));

// Every class byte is taken: whether it names a class the monitor can use is the monitor's to judge (an input error
// it reports, not a frame it drops).
template <>
constexpr auto kTable<TrackQuality> = table(MessageId::track_quality,
                                            as_is(track_quality::quality_class, &TrackQuality::quality_class));

template <>
constexpr auto kTable<DerailmentStatus> = table(MessageId::derailment_status,
                                                as_is(derailment_status::level, &DerailmentStatus::level),
                                                as_is(derailment_status::dq_max, &DerailmentStatus::dq_max),
                                                wheel_code(derailment_status::wheel, &DerailmentStatus::wheel),
                                                as_is(derailment_status::flags, &DerailmentStatus::flags),
                                                as_is(derailment_status::dq_limit, &DerailmentStatus::dq_limit));

template <>
constexpr auto kTable<DerailmentWheelsA> = array_table(MessageId::derailment_wheels_a, derailment_wheels_a::dq_1l,
                                                       &DerailmentWheelsA::dq);

template <>
constexpr auto kTable<DerailmentWheelsB> = array_table(MessageId::derailment_wheels_b, derailment_wheels_b::dq_3l,
                                                       &DerailmentWheelsB::dq);

template <>
constexpr auto kTable<AxleForces> = array_table(MessageId::axle_forces, axle_forces::sum_y1_kN, &AxleForces::sum_y_kN);

template <>
constexpr auto kTable<DerailmentCriteriaA> =
    table(MessageId::derailment_criteria_a, as_is(derailment_criteria_a::exceeded, &DerailmentCriteriaA::exceeded),
          as_is(derailment_criteria_a::wheel_dq_2m, &DerailmentCriteriaA::wheel_dq_2m),
          as_is(derailment_criteria_a::wheel_dq_sustained, &DerailmentCriteriaA::wheel_dq_sustained),
          as_is(derailment_criteria_a::wheel_lv_5ft, &DerailmentCriteriaA::wheel_lv_5ft),
          as_is(derailment_criteria_a::truck_side_lv_5ft, &DerailmentCriteriaA::truck_side_lv_5ft));

template <>
constexpr auto kTable<DerailmentCriteriaB> =
    table(MessageId::derailment_criteria_b,
          as_is(derailment_criteria_b::track_shift_kN, &DerailmentCriteriaB::track_shift_kN),
          as_is(derailment_criteria_b::axle_lateral_ratio, &DerailmentCriteriaB::axle_lateral_ratio),
          as_is(derailment_criteria_b::wheel_unloading_5ft, &DerailmentCriteriaB::wheel_unloading_5ft),
          as_is(derailment_criteria_b::weinstock_sum, &DerailmentCriteriaB::weinstock_sum),
          as_is(derailment_criteria_b::unloading_max, &DerailmentCriteriaB::unloading_max));

// Largest real time to limit: raw 255 (25.5 s) is reserved for "none".
inline constexpr double kMaxTimeToLimitS = 25.4;

template <>
constexpr auto kTable<DerailmentAlert> = table(
    MessageId::derailment_alert, as_is(derailment_alert::level, &DerailmentAlert::level),
    as_is(derailment_alert::dq, &DerailmentAlert::dq), wheel_code(derailment_alert::wheel, &DerailmentAlert::wheel),
    as_is(derailment_alert::reason, &DerailmentAlert::reason),
    optional_raw(derailment_alert::time_to_limit_s, &DerailmentAlert::time_to_limit_s,
                 derailment_alert::kTimeToLimitNoneRaw, kMaxTimeToLimitS),
    as_is(derailment_alert::safe_speed_kmh, &DerailmentAlert::safe_speed_kmh),
    as_is(derailment_alert::safe_speed_source, &DerailmentAlert::safe_speed_source));

template <>
constexpr auto kTable<MonitorHealth> = table(MessageId::monitor_health,
                                             code_up_to(monitor_health::fault, &MonitorHealth::fault,
                                                        monitor::MonitorFault::tick_deadline_missed),
                                             as_is(monitor_health::overruns, &MonitorHealth::overruns),
                                             as_is(monitor_health::cycle_max_us, &MonitorHealth::cycle_max_us),
                                             as_is(monitor_health::rejected_frames, &MonitorHealth::rejected_frames));

template <>
constexpr auto kTable<DerailmentLimits> =
    table(MessageId::derailment_limits, as_is(derailment_limits::caution_dq, &DerailmentLimits::caution_dq),
          as_is(derailment_limits::warning_dq, &DerailmentLimits::warning_dq),
          as_is(derailment_limits::critical_dq, &DerailmentLimits::critical_dq),
          as_is(derailment_limits::wheel_nadal, &DerailmentLimits::wheel_nadal),
          as_is(derailment_limits::weinstock_limit, &DerailmentLimits::weinstock_limit),
          as_is(derailment_limits::track_shift_kN, &DerailmentLimits::track_shift_kN));

template <>
constexpr auto kTable<TrackQualityInForce> =
    table(MessageId::track_quality_in_force, as_is(track_quality_in_force::from_bus, &TrackQualityInForce::from_bus),
          as_is(track_quality_in_force::not_held, &TrackQualityInForce::not_held),
          as_is(track_quality_in_force::quality_class, &TrackQualityInForce::quality_class),
          as_is(track_quality_in_force::not_held_frames, &TrackQualityInForce::not_held_frames));

// A record frame of a paired channel: the typed message says which channel sent it (messages.hpp).
template <>
constexpr auto kTable<ChannelCheckTick> =
    paired_table(MessageId::channel_check_tick_a, MessageId::channel_check_tick_b,
                 as_is(channel_check_tick::input_count, &ChannelCheckTick::input_count),
                 as_is(channel_check_tick::previous_input_count, &ChannelCheckTick::previous_input_count),
                 as_is(channel_check_tick::tick, &ChannelCheckTick::tick));

template <>
constexpr auto kTable<ChannelCheckInputs> =
    paired_table(MessageId::channel_check_inputs_a, MessageId::channel_check_inputs_b,
                 as_is(channel_check_inputs::inputs_digest, &ChannelCheckInputs::inputs_digest),
                 as_is(channel_check_inputs::report_hash_low, &ChannelCheckInputs::report_hash_low));

template <>
constexpr auto kTable<ChannelCheckResult> =
    paired_table(MessageId::channel_check_result_a, MessageId::channel_check_result_b,
                 as_is(channel_check_result::report_hash_high, &ChannelCheckResult::report_hash_high),
                 as_is(channel_check_result::state_hash, &ChannelCheckResult::state_hash));

template <class Msg>
concept PairedMessage = requires(const Msg& m) {
  m.sender;
};

// The layout (the master's descriptor, or the only one).
template <class Msg>
constexpr const MessageDescriptor& descriptor() {
  return message(kTable<Msg>.id);
}
// The descriptor a message is sent with: a paired channel's at its sender's id.
template <class Msg>
constexpr const MessageDescriptor& descriptor_of(const Msg& m) {
  if constexpr (PairedMessage<Msg>) {
    return message(m.sender == monitor::PairRole::checker ? kTable<Msg>.checker_id : kTable<Msg>.id);
  } else {
    return descriptor<Msg>();
  }
}
// The descriptor a received frame is checked with: the checker's at its id, else the message's.
template <class Msg>
constexpr const MessageDescriptor& descriptor_for(std::uint32_t id) {
  return id == static_cast<std::uint32_t>(kTable<Msg>.checker_id) ? message(kTable<Msg>.checker_id) : descriptor<Msg>();
}

// The checker's message has the master's layout, signal for signal (only names and ids differ).
template <class Msg>
constexpr bool checker_has_the_layout() {
  const std::span<const SignalDescriptor> a = descriptor<Msg>().signals;
  const std::span<const SignalDescriptor> b = message(kTable<Msg>.checker_id).signals;
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].start_bit != b[i].start_bit || a[i].length != b[i].length || a[i].is_signed != b[i].is_signed ||
        a[i].factor != b[i].factor || a[i].offset != b[i].offset || a[i].min != b[i].min || a[i].max != b[i].max ||
        a[i].role != b[i].role)
      return false;
  }
  return descriptor<Msg>().dlc == message(kTable<Msg>.checker_id).dlc;
}

// Every data signal of the message has exactly one row, and the E2E header none.
template <class Msg>
constexpr bool maps_every_data_signal() {
  std::array<int, kMaxSignalsPerMessage> rows_of{};
  std::apply([&](const auto&... row) { (++rows_of[row.signal], ...); }, kTable<Msg>.rows);
  const std::span<const SignalDescriptor> signals = descriptor<Msg>().signals;
  for (std::size_t i = 0; i < rows_of.size(); ++i) {
    const bool data = i < signals.size() && signals[i].role == SignalRole::data;
    if (rows_of[i] != (data ? 1 : 0)) return false;
  }
  return true;
}

template <class Msg>
EncodeResult encode_typed(const Msg& msg) {
  static_assert(maps_every_data_signal<Msg>(), "a message's table must map each data signal once");
  static_assert(checker_has_the_layout<Msg>(), "a paired message's two ids must share one layout");
  const std::span<const SignalDescriptor> signals = descriptor<Msg>().signals;
  Adjust adjust;
  PhysicalValues values{};
  std::apply([&](const auto&... row) { ((values[row.signal] = row.to_value(msg, signals[row.signal], adjust)), ...); },
             kTable<Msg>.rows);
  EncodeResult result = encode_frame(descriptor_of(msg), values, msg.counter);
  result.status = worst(result.status, adjust.status);
  result.clamped_signals = static_cast<std::uint8_t>(result.clamped_signals + adjust.count);
  return result;
}

// Sets every member from its value; false when one of them is not a value the message can hold.
template <class Msg>
bool from_values(const PhysicalValues& values, Msg& m) {
  const std::span<const SignalDescriptor> signals = descriptor<Msg>().signals;
  bool valid = true;
  std::apply(
      [&](const auto&... row) { ((valid = row.from_value(values[row.signal], signals[row.signal], m) && valid), ...); },
      kTable<Msg>.rows);
  return valid;
}

// The receiver's part of a decode, for every message: a frame that passed the stateless checks has its counter
// checked; then the receiver counts the frame accepted or rejected. Not inlined: one copy, not one per message (the
// image's size).
[[gnu::noinline]] DecodeResult settle(RejectReason reason, std::uint8_t counter, E2eReceiver& receiver) {
  CounterCheck sequence;
  if (reason == RejectReason::none) {
    sequence = receiver.check(counter);
    reason = sequence.reason;
  }
  if (reason != RejectReason::none) {
    receiver.reject(reason, counter);
    return {reason, 0};
  }
  receiver.accept(counter, sequence.lost_frames);
  return {RejectReason::none, sequence.lost_frames};
}

template <class Msg>
DecodeResult decode_typed(const CanFrame& frame, E2eReceiver& receiver, Msg& out) {
  PhysicalValues values{};
  std::uint8_t counter = 0;
  RejectReason reason = decode_frame(descriptor_for<Msg>(frame.id), frame, values, counter);
  Msg decoded{};  // built aside so that `out` changes only on acceptance
  if (reason == RejectReason::none && !from_values(values, decoded)) {
    reason = RejectReason::signal_out_of_range;
  }
  if constexpr (PairedMessage<Msg>) {
    decoded.sender = frame.id == static_cast<std::uint32_t>(kTable<Msg>.checker_id) ? monitor::PairRole::checker
                                                                                    : monitor::PairRole::master;
  }
  const DecodeResult result = settle(reason, counter, receiver);
  if (result.accepted()) {
    decoded.counter = counter;
    out = decoded;
  }
  return result;
}

}  // namespace

// The typed functions of message_codec.hpp, one line per message.
// NOLINTBEGIN(bugprone-macro-parentheses): Msg is a type name
#define DERAIL_CAN_TYPED_CODEC(Msg)                                             \
  EncodeResult encode(const Msg& msg) { return encode_typed(msg); }             \
  DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, Msg& out) { \
    return decode_typed(frame, receiver, out);                                  \
  }
// NOLINTEND(bugprone-macro-parentheses)
DERAIL_CAN_TYPED_CODEC(VehicleMotion)
DERAIL_CAN_TYPED_CODEC(TrackGeometry)
DERAIL_CAN_TYPED_CODEC(TrackPreview)
DERAIL_CAN_TYPED_CODEC(TrackQuality)
DERAIL_CAN_TYPED_CODEC(DerailmentStatus)
DERAIL_CAN_TYPED_CODEC(DerailmentWheelsA)
DERAIL_CAN_TYPED_CODEC(DerailmentWheelsB)
DERAIL_CAN_TYPED_CODEC(AxleForces)
DERAIL_CAN_TYPED_CODEC(DerailmentCriteriaA)
DERAIL_CAN_TYPED_CODEC(DerailmentCriteriaB)
DERAIL_CAN_TYPED_CODEC(DerailmentLimits)
DERAIL_CAN_TYPED_CODEC(DerailmentAlert)
DERAIL_CAN_TYPED_CODEC(MonitorHealth)
DERAIL_CAN_TYPED_CODEC(TrackQualityInForce)
DERAIL_CAN_TYPED_CODEC(ChannelCheckTick)
DERAIL_CAN_TYPED_CODEC(ChannelCheckInputs)
DERAIL_CAN_TYPED_CODEC(ChannelCheckResult)
#undef DERAIL_CAN_TYPED_CODEC

}  // namespace derail::can
