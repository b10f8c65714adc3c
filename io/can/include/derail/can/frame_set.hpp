#pragma once
// The derail CAN frame set as one constexpr table: message ids, DLC, E2E Data IDs and
// every signal's layout, factor and range. Mirrors io/derail.dbc; the codec uses only this table,
// and tests/can/dbc_consistency_test fails when the two disagree.
#include <array>
#include <cstddef>
#include <cstdint>

#include "derail/can/signal_descriptor.hpp"

namespace derail::can {
// The signal tables mirror io/derail.dbc row for row and are laid out by hand.
// clang-format off

enum class MessageId : std::uint32_t {
  vehicle_motion = 0x110,
  track_geometry = 0x120,
  track_preview = 0x121,
  track_quality = 0x122,
  derailment_status = 0x210,
  derailment_wheels_a = 0x211,
  derailment_wheels_b = 0x212,
  axle_forces = 0x213,
  derailment_criteria_a = 0x214,
  derailment_criteria_b = 0x215,
  derailment_alert = 0x220,
  monitor_health = 0x230,
  derailment_limits = 0x231,
  track_quality_in_force = 0x232,
  // A paired channel's per-tick record (docs/safety.md), three frames: channel A (master), then channel B
  // (checker) four ids above.
  channel_check_tick_a = 0x240,
  channel_check_inputs_a = 0x241,
  channel_check_result_a = 0x242,
  channel_check_tick_b = 0x244,
  channel_check_inputs_b = 0x245,
  channel_check_result_b = 0x246,
};

namespace detail {
constexpr SignalDescriptor e2e_crc(std::string_view name) {
  return {.name = name, .start_bit = 0, .length = 8, .is_signed = false, .factor = 1, .offset = 0,
          .min = 0, .max = 255, .unit = "", .role = SignalRole::e2e_crc};
}
constexpr SignalDescriptor e2e_counter(std::string_view name) {
  return {.name = name, .start_bit = 8, .length = 4, .is_signed = false, .factor = 1, .offset = 0,
          .min = 0, .max = 15, .unit = "", .role = SignalRole::e2e_counter};
}
// A 1-bit flag, 0 or 1.
constexpr SignalDescriptor flag(std::string_view name, std::uint8_t start_bit) {
  return {.name = name, .start_bit = start_bit, .length = 1, .is_signed = false, .factor = 1,
          .offset = 0, .min = 0, .max = 1, .unit = ""};
}
// A signed 12-bit Y/Q, 0.001 per bit, full range.
constexpr SignalDescriptor wheel_dq(std::string_view name, std::uint8_t start_bit) {
  return {.name = name, .start_bit = start_bit, .length = 12, .is_signed = true, .factor = 0.001,
          .offset = 0, .min = -2.048, .max = 2.047, .unit = ""};
}
// A signed 12-bit axle force, 0.1 kN per bit, full range.
constexpr SignalDescriptor axle_force_kN(std::string_view name, std::uint8_t start_bit) {
  return {.name = name, .start_bit = start_bit, .length = 12, .is_signed = true, .factor = 0.1,
          .offset = 0, .min = -204.8, .max = 204.7, .unit = "kN"};
}
// A signed 24-bit curvature, 1e-7 1/m per bit, full range.
constexpr SignalDescriptor curvature_per_m(std::string_view name, std::uint8_t start_bit) {
  return {.name = name, .start_bit = start_bit, .length = 24, .is_signed = true, .factor = 1e-7,
          .offset = 0, .min = -0.8388608, .max = 0.8388607, .unit = "1/m"};
}
// A criterion's value: `bits` long from start_bit, `factor` per bit, the field's whole range.
constexpr SignalDescriptor criterion_value(std::string_view name, std::uint8_t start_bit, std::uint8_t bits,
                                           bool is_signed, double factor, std::string_view unit = "") {
  const double top = static_cast<double>((std::int64_t{1} << (is_signed ? bits - 1 : bits)) - 1) * factor;
  const double bottom = is_signed ? -static_cast<double>(std::int64_t{1} << (bits - 1)) * factor : 0.0;
  return {.name = name, .start_bit = start_bit, .length = bits, .is_signed = is_signed, .factor = factor,
          .offset = 0, .min = bottom, .max = top, .unit = unit};
}
// An unsigned 16-bit count, 1 per bit, full range.
constexpr SignalDescriptor count16(std::string_view name, std::uint8_t start_bit,
                                   std::string_view unit = "") {
  return {.name = name, .start_bit = start_bit, .length = 16, .is_signed = false, .factor = 1,
          .offset = 0, .min = 0, .max = 65535, .unit = unit};
}
// An unsigned 32-bit value (a tick number, a hash), 1 per bit, full range.
constexpr SignalDescriptor count32(std::string_view name, std::uint8_t start_bit) {
  return {.name = name, .start_bit = start_bit, .length = 32, .is_signed = false, .factor = 1,
          .offset = 0, .min = 0, .max = 4294967295.0, .unit = ""};
}
// An unsigned count of `bits`, 1 per bit, full range.
constexpr SignalDescriptor count_bits(std::string_view name, std::uint8_t start_bit, std::uint8_t bits) {
  return {.name = name, .start_bit = start_bit, .length = bits, .is_signed = false, .factor = 1,
          .offset = 0, .min = 0, .max = static_cast<double>((std::int64_t{1} << bits) - 1), .unit = ""};
}
}  // namespace detail

// Signal indices per message: the position of each signal in its table below.
namespace vehicle_motion {
enum Signal : std::size_t { crc, counter, speed_kmh, accel_mps2, valid, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("VM_CRC"),
    detail::e2e_counter("VM_Counter"),
    {.name = "VM_SpeedKmh", .start_bit = 16, .length = 16, .is_signed = false, .factor = 0.01,
     .offset = 0, .min = 0, .max = 655.35, .unit = "km/h"},
    {.name = "VM_AccelMps2", .start_bit = 32, .length = 16, .is_signed = true, .factor = 0.001,
     .offset = 0, .min = -32.768, .max = 32.767, .unit = "m/s2"},
    detail::flag("VM_Valid", 48),
}};
}  // namespace vehicle_motion

namespace track_geometry {
enum Signal : std::size_t { crc, counter, curvature_per_m, cant_mm, valid, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("TG_CRC"),
    detail::e2e_counter("TG_Counter"),
    detail::curvature_per_m("TG_CurvaturePerM", 16),
    {.name = "TG_CantMm", .start_bit = 40, .length = 16, .is_signed = false, .factor = 0.01,
     .offset = 0, .min = 0, .max = 655.35, .unit = "mm"},
    detail::flag("TG_Valid", 56),
}};
}  // namespace track_geometry

namespace track_preview {
enum Signal : std::size_t { crc, counter, distance_m, curvature_per_m, cant_mm, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("TP_CRC"),
    detail::e2e_counter("TP_Counter"),
    {.name = "TP_DistanceM", .start_bit = 16, .length = 16, .is_signed = false, .factor = 0.5,
     .offset = 0, .min = 0, .max = 32767.5, .unit = "m"},
    detail::curvature_per_m("TP_CurvaturePerM", 32),
    {.name = "TP_CantMm", .start_bit = 56, .length = 8, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 255, .unit = "mm"},
}};
}  // namespace track_preview

namespace track_quality {
enum Signal : std::size_t { crc, counter, quality_class, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("TQ_CRC"),
    detail::e2e_counter("TQ_Counter"),
    {.name = "TQ_Class", .start_bit = 16, .length = 8, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 255, .unit = ""},
}};
}  // namespace track_quality

namespace derailment_status {
enum Signal : std::size_t { crc, counter, level, dq_max, wheel, flags, dq_limit, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("DS_CRC"),
    detail::e2e_counter("DS_Counter"),
    {.name = "DS_Level", .start_bit = 12, .length = 4, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 3, .unit = ""},
    {.name = "DS_DqMax", .start_bit = 16, .length = 16, .is_signed = true, .factor = 0.0001,
     .offset = 0, .min = -3.2768, .max = 3.2767, .unit = ""},
    {.name = "DS_Wheel", .start_bit = 32, .length = 4, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 15, .unit = ""},
    {.name = "DS_Flags", .start_bit = 36, .length = 12, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 4095, .unit = ""},
    {.name = "DS_DqLimit", .start_bit = 48, .length = 16, .is_signed = false, .factor = 0.0001,
     .offset = 0, .min = 0, .max = 6.5535, .unit = ""},
}};
}  // namespace derailment_status

namespace derailment_wheels_a {
enum Signal : std::size_t { crc, counter, dq_1l, dq_1r, dq_2l, dq_2r, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("WA_CRC"),
    detail::e2e_counter("WA_Counter"),
    detail::wheel_dq("WA_Dq1L", 16),
    detail::wheel_dq("WA_Dq1R", 28),
    detail::wheel_dq("WA_Dq2L", 40),
    detail::wheel_dq("WA_Dq2R", 52),
}};
}  // namespace derailment_wheels_a

namespace derailment_wheels_b {
enum Signal : std::size_t { crc, counter, dq_3l, dq_3r, dq_4l, dq_4r, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("WB_CRC"),
    detail::e2e_counter("WB_Counter"),
    detail::wheel_dq("WB_Dq3L", 16),
    detail::wheel_dq("WB_Dq3R", 28),
    detail::wheel_dq("WB_Dq4L", 40),
    detail::wheel_dq("WB_Dq4R", 52),
}};
}  // namespace derailment_wheels_b

namespace axle_forces {
enum Signal : std::size_t { crc, counter, sum_y1_kN, sum_y2_kN, sum_y3_kN, sum_y4_kN, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("AF_CRC"),
    detail::e2e_counter("AF_Counter"),
    detail::axle_force_kN("AF_SumY1kN", 16),
    detail::axle_force_kN("AF_SumY2kN", 28),
    detail::axle_force_kN("AF_SumY3kN", 40),
    detail::axle_force_kN("AF_SumY4kN", 52),
}};
}  // namespace axle_forces

namespace derailment_criteria_a {
enum Signal : std::size_t {
  crc, counter, exceeded, wheel_dq_2m, wheel_dq_sustained, wheel_lv_5ft, truck_side_lv_5ft, signal_count
};
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("CA_CRC"),
    detail::e2e_counter("CA_Counter"),
    {.name = "CA_Exceeded", .start_bit = 12, .length = 8, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 255, .unit = ""},
    detail::criterion_value("CA_WheelDq2m", 20, 11, true, 0.002),
    detail::criterion_value("CA_WheelDqSustained", 31, 11, true, 0.002),
    detail::criterion_value("CA_WheelLv5ft", 42, 11, true, 0.002),
    detail::criterion_value("CA_TruckSideLv5ft", 53, 11, true, 0.002),
}};
}  // namespace derailment_criteria_a

namespace derailment_criteria_b {
enum Signal : std::size_t {
  crc, counter, track_shift_kN, axle_lateral_ratio, wheel_unloading_5ft, weinstock_sum, unloading_max, signal_count
};
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("CB_CRC"),
    detail::e2e_counter("CB_Counter"),
    detail::criterion_value("CB_TrackShiftKn", 12, 11, false, 0.1, "kN"),
    detail::criterion_value("CB_AxleLateralRatio", 23, 10, false, 0.002),
    detail::criterion_value("CB_WheelUnloading5ft", 33, 10, true, 0.002),
    detail::criterion_value("CB_WeinstockSum", 43, 11, false, 0.002),
    detail::criterion_value("CB_UnloadingMax", 54, 10, true, 0.002),
}};
}  // namespace derailment_criteria_b

namespace derailment_limits {
enum Signal : std::size_t {
  crc, counter, caution_dq, warning_dq, critical_dq, wheel_nadal, weinstock_limit, track_shift_kN, signal_count
};
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("DL_CRC"),
    detail::e2e_counter("DL_Counter"),
    detail::criterion_value("DL_CautionDq", 12, 8, false, 0.01),
    detail::criterion_value("DL_WarningDq", 20, 8, false, 0.01),
    detail::criterion_value("DL_CriticalDq", 28, 8, false, 0.01),
    detail::criterion_value("DL_WheelNadal", 36, 8, false, 0.01),
    detail::criterion_value("DL_WeinstockLimit", 44, 9, false, 0.01),
    detail::criterion_value("DL_TrackShiftKn", 53, 10, false, 0.1, "kN"),
}};
}  // namespace derailment_limits

namespace track_quality_in_force {
enum Signal : std::size_t { crc, counter, from_bus, not_held, quality_class, not_held_frames, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("QF_CRC"),
    detail::e2e_counter("QF_Counter"),
    detail::flag("QF_FromBus", 12),
    detail::flag("QF_NotHeld", 13),
    {.name = "QF_Class", .start_bit = 16, .length = 8, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 255, .unit = ""},
    detail::count16("QF_NotHeldFrames", 32),
}};
}  // namespace track_quality_in_force

namespace derailment_alert {
enum Signal : std::size_t {
  crc, counter, level, dq, wheel, reason, time_to_limit_s, safe_speed_kmh, safe_speed_source, signal_count
};
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("DA_CRC"),
    detail::e2e_counter("DA_Counter"),
    {.name = "DA_Level", .start_bit = 12, .length = 4, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 3, .unit = ""},
    {.name = "DA_Dq", .start_bit = 16, .length = 16, .is_signed = true, .factor = 0.0001,
     .offset = 0, .min = -3.2768, .max = 3.2767, .unit = ""},
    {.name = "DA_Wheel", .start_bit = 32, .length = 4, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 15, .unit = ""},
    {.name = "DA_Reason", .start_bit = 36, .length = 4, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 7, .unit = ""},
    {.name = "DA_TimeToLimitS", .start_bit = 40, .length = 8, .is_signed = false, .factor = 0.1,
     .offset = 0, .min = 0, .max = 25.5, .unit = "s"},
    {.name = "DA_SafeSpeedKmh", .start_bit = 48, .length = 13, .is_signed = false,
     .factor = 0.1, .offset = 0, .min = 0, .max = 819.1, .unit = "km/h"},
    {.name = "DA_SafeSpeedSource", .start_bit = 61, .length = 3, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 3, .unit = ""},
}};
// Raw DA_TimeToLimitS that means "no limit ahead".
inline constexpr std::int64_t kTimeToLimitNoneRaw = 255;
}  // namespace derailment_alert

namespace monitor_health {
enum Signal : std::size_t { crc, counter, fault, overruns, cycle_max_us, rejected_frames, signal_count };
inline constexpr std::array<SignalDescriptor, signal_count> kSignals{{
    detail::e2e_crc("MH_CRC"),
    detail::e2e_counter("MH_Counter"),
    {.name = "MH_Fault", .start_bit = 12, .length = 4, .is_signed = false, .factor = 1,
     .offset = 0, .min = 0, .max = 15, .unit = ""},
    detail::count16("MH_Overruns", 16),
    detail::count16("MH_CycleMaxUs", 32, "us"),
    detail::count16("MH_RejectedFrames", 48),
}};
}  // namespace monitor_health

// The three frames of a paired channel's record: one layout each, shared by both channels (signals KTA_, KIA_,
// KRA_ of the master's tick, inputs and result frames; KTB_, KIB_, KRB_ of the checker's).
namespace channel_check_tick {
enum Signal : std::size_t { crc, counter, input_count, previous_input_count, tick, signal_count };
constexpr std::array<SignalDescriptor, signal_count> signals(std::string_view crc, std::string_view counter,
                                                             std::string_view input_count,
                                                             std::string_view previous_input_count,
                                                             std::string_view tick) {
  return {{detail::e2e_crc(crc), detail::e2e_counter(counter), detail::count_bits(input_count, 12, 10),
           detail::count_bits(previous_input_count, 22, 10), detail::count32(tick, 32)}};
}
inline constexpr auto kSignalsA = signals("KTA_CRC", "KTA_Counter", "KTA_InputCount", "KTA_PreviousInputCount",
                                          "KTA_Tick");
inline constexpr auto kSignalsB = signals("KTB_CRC", "KTB_Counter", "KTB_InputCount", "KTB_PreviousInputCount",
                                          "KTB_Tick");
}  // namespace channel_check_tick

namespace channel_check_inputs {
enum Signal : std::size_t { crc, counter, inputs_digest, report_hash_low, signal_count };
constexpr std::array<SignalDescriptor, signal_count> signals(std::string_view crc, std::string_view counter,
                                                             std::string_view inputs_digest,
                                                             std::string_view report_hash_low) {
  return {{detail::e2e_crc(crc), detail::e2e_counter(counter), detail::count32(inputs_digest, 16),
           detail::count16(report_hash_low, 48)}};
}
inline constexpr auto kSignalsA = signals("KIA_CRC", "KIA_Counter", "KIA_InputsDigest", "KIA_ReportHashLow");
inline constexpr auto kSignalsB = signals("KIB_CRC", "KIB_Counter", "KIB_InputsDigest", "KIB_ReportHashLow");
}  // namespace channel_check_inputs

namespace channel_check_result {
enum Signal : std::size_t { crc, counter, report_hash_high, state_hash, signal_count };
constexpr std::array<SignalDescriptor, signal_count> signals(std::string_view crc, std::string_view counter,
                                                             std::string_view report_hash_high,
                                                             std::string_view state_hash) {
  return {{detail::e2e_crc(crc), detail::e2e_counter(counter), detail::count16(report_hash_high, 16),
           detail::count32(state_hash, 32)}};
}
inline constexpr auto kSignalsA = signals("KRA_CRC", "KRA_Counter", "KRA_ReportHashHigh", "KRA_StateHash");
inline constexpr auto kSignalsB = signals("KRB_CRC", "KRB_Counter", "KRB_ReportHashHigh", "KRB_StateHash");
}  // namespace channel_check_result

inline constexpr std::size_t kMessageCount = 20;

// Every message of the frame set, in DBC order.
inline constexpr std::array<MessageDescriptor, kMessageCount> kFrameSet{{
    {.id = 0x110, .name = "VehicleMotion", .dlc = 8, .e2e_data_id = 0x10, .sender = "Train",
     .signals = vehicle_motion::kSignals},
    {.id = 0x120, .name = "TrackGeometry", .dlc = 8, .e2e_data_id = 0x20, .sender = "Train",
     .signals = track_geometry::kSignals},
    {.id = 0x121, .name = "TrackPreview", .dlc = 8, .e2e_data_id = 0x21, .sender = "Train",
     .signals = track_preview::kSignals},
    {.id = 0x122, .name = "TrackQuality", .dlc = 8, .e2e_data_id = 0x22, .sender = "Train",
     .signals = track_quality::kSignals},
    {.id = 0x210, .name = "DerailmentStatus", .dlc = 8, .e2e_data_id = 0x90,
     .sender = "DerailMonitor", .signals = derailment_status::kSignals},
    {.id = 0x211, .name = "DerailmentWheelsA", .dlc = 8, .e2e_data_id = 0x91,
     .sender = "DerailMonitor", .signals = derailment_wheels_a::kSignals},
    {.id = 0x212, .name = "DerailmentWheelsB", .dlc = 8, .e2e_data_id = 0x92,
     .sender = "DerailMonitor", .signals = derailment_wheels_b::kSignals},
    {.id = 0x213, .name = "AxleForces", .dlc = 8, .e2e_data_id = 0x93, .sender = "DerailMonitor",
     .signals = axle_forces::kSignals},
    {.id = 0x214, .name = "DerailmentCriteriaA", .dlc = 8, .e2e_data_id = 0x94, .sender = "DerailMonitor",
     .signals = derailment_criteria_a::kSignals},
    {.id = 0x215, .name = "DerailmentCriteriaB", .dlc = 8, .e2e_data_id = 0x95, .sender = "DerailMonitor",
     .signals = derailment_criteria_b::kSignals},
    {.id = 0x220, .name = "DerailmentAlert", .dlc = 8, .e2e_data_id = 0xA0,
     .sender = "DerailMonitor", .signals = derailment_alert::kSignals},
    {.id = 0x230, .name = "MonitorHealth", .dlc = 8, .e2e_data_id = 0xB0,
     .sender = "DerailMonitor", .signals = monitor_health::kSignals},
    {.id = 0x231, .name = "DerailmentLimits", .dlc = 8, .e2e_data_id = 0xB1,
     .sender = "DerailMonitor", .signals = derailment_limits::kSignals},
    {.id = 0x232, .name = "TrackQualityInForce", .dlc = 8, .e2e_data_id = 0xB2,
     .sender = "DerailMonitor", .signals = track_quality_in_force::kSignals},
    {.id = 0x240, .name = "ChannelCheckTickA", .dlc = 8, .e2e_data_id = 0xC0, .sender = "DerailMonitorA",
     .signals = channel_check_tick::kSignalsA},
    {.id = 0x241, .name = "ChannelCheckInputsA", .dlc = 8, .e2e_data_id = 0xC1, .sender = "DerailMonitorA",
     .signals = channel_check_inputs::kSignalsA},
    {.id = 0x242, .name = "ChannelCheckResultA", .dlc = 8, .e2e_data_id = 0xC2, .sender = "DerailMonitorA",
     .signals = channel_check_result::kSignalsA},
    {.id = 0x244, .name = "ChannelCheckTickB", .dlc = 8, .e2e_data_id = 0xC4, .sender = "DerailMonitorB",
     .signals = channel_check_tick::kSignalsB},
    {.id = 0x245, .name = "ChannelCheckInputsB", .dlc = 8, .e2e_data_id = 0xC5, .sender = "DerailMonitorB",
     .signals = channel_check_inputs::kSignalsB},
    {.id = 0x246, .name = "ChannelCheckResultB", .dlc = 8, .e2e_data_id = 0xC6, .sender = "DerailMonitorB",
     .signals = channel_check_result::kSignalsB},
}};

// The descriptor of a message id, or nullptr when the id is not in the frame set.
constexpr const MessageDescriptor* find_message(std::uint32_t id) {
  for (const MessageDescriptor& m : kFrameSet) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

constexpr const MessageDescriptor& message(MessageId id) {
  // Every MessageId is in the table (checked by the static_assert below).
  return *find_message(static_cast<std::uint32_t>(id));
}

// The monitor's cyclic input messages, in this order wherever such an input is an index (the HIL's
// input rates, a receiver per input): each is sent at a rate and goes stale when it stops.
inline constexpr std::array<MessageId, 3> kCyclicInputMessages{MessageId::vehicle_motion, MessageId::track_geometry,
                                                              MessageId::track_preview};
// Index of a cyclic input message in kCyclicInputMessages, or -1 for any other id.
constexpr int cyclic_input_index(std::uint32_t id) {
  for (std::size_t i = 0; i < kCyclicInputMessages.size(); ++i)
    if (static_cast<std::uint32_t>(kCyclicInputMessages[i]) == id) return static_cast<int>(i);
  return -1;
}
// Every message the monitor receives: the cyclic inputs and TrackQuality (sent on a change of
// section and repeated; it never goes stale: a class is in force until another is received).
inline constexpr std::array<std::uint32_t, 4> kInputMessageIds{
    static_cast<std::uint32_t>(kCyclicInputMessages[0]), static_cast<std::uint32_t>(kCyclicInputMessages[1]),
    static_cast<std::uint32_t>(kCyclicInputMessages[2]), static_cast<std::uint32_t>(MessageId::track_quality)};
// An id the monitor receives (the ids a receiver of its inputs filters for).
constexpr bool is_input_message(std::uint32_t id) {
  for (const std::uint32_t i : kInputMessageIds)
    if (i == id) return true;
  return false;
}

// A paired channel's record frames, in sending order (tick, inputs, result): [0] channel A's (the master's),
// [1] channel B's (the checker's). Not inputs of a monitor: a paired channel takes its peer's frames apart
// (firmware/monitor check_frames.hpp).
inline constexpr std::array<std::array<MessageId, 3>, 2> kChannelCheckMessages{{
    {MessageId::channel_check_tick_a, MessageId::channel_check_inputs_a, MessageId::channel_check_result_a},
    {MessageId::channel_check_tick_b, MessageId::channel_check_inputs_b, MessageId::channel_check_result_b},
}};
// An id of either channel's record frames.
constexpr bool is_channel_check_message(std::uint32_t id) {
  for (const auto& channel : kChannelCheckMessages)
    for (const MessageId m : channel)
      if (static_cast<std::uint32_t>(m) == id) return true;
  return false;
}

namespace detail {
// Layout rules the codec relies on, checked at compile time.
constexpr bool frame_set_is_well_formed() {
  for (const MessageDescriptor& m : kFrameSet) {
    if (m.dlc != 8 || m.signals.size() > kMaxSignalsPerMessage || m.signals.size() < 2) return false;
    // E2E header: CRC at 0|8, counter at 8|4, first in every table.
    if (m.signals[0].role != SignalRole::e2e_crc || m.signals[0].start_bit != 0 ||
        m.signals[0].length != 8)
      return false;
    if (m.signals[1].role != SignalRole::e2e_counter || m.signals[1].start_bit != 8 ||
        m.signals[1].length != 4)
      return false;
    std::uint64_t used = 0;
    for (const SignalDescriptor& s : m.signals) {
      if (s.length < 1 || s.length > 32 || s.start_bit + s.length > m.dlc * 8) return false;
      if (!(s.factor > 0)) return false;
      if (s.raw_min() < s.field_min() || s.raw_max() > s.field_max() || s.raw_min() > s.raw_max())
        return false;
      const std::uint64_t bits = ((std::uint64_t{1} << s.length) - 1) << s.start_bit;
      if ((used & bits) != 0) return false;  // overlapping signals
      used |= bits;
    }
  }
  for (std::size_t i = 0; i < kFrameSet.size(); ++i)
    for (std::size_t j = i + 1; j < kFrameSet.size(); ++j)
      if (kFrameSet[i].id == kFrameSet[j].id) return false;
  return true;
}
static_assert(frame_set_is_well_formed(), "frame set violates the codec's layout rules");
constexpr bool has_message(MessageId id) {
  for (const MessageDescriptor& m : kFrameSet) {
    if (m.id == static_cast<std::uint32_t>(id)) return true;
  }
  return false;
}
static_assert(has_message(MessageId::vehicle_motion) && has_message(MessageId::track_geometry) &&
              has_message(MessageId::track_preview) && has_message(MessageId::derailment_status) &&
              has_message(MessageId::derailment_wheels_a) &&
              has_message(MessageId::derailment_wheels_b) && has_message(MessageId::axle_forces) &&
              has_message(MessageId::derailment_alert) && has_message(MessageId::monitor_health) &&
              has_message(MessageId::derailment_criteria_a) && has_message(MessageId::derailment_criteria_b) &&
              has_message(MessageId::derailment_limits) && has_message(MessageId::track_quality) &&
              has_message(MessageId::track_quality_in_force) && has_message(MessageId::channel_check_tick_a) &&
              has_message(MessageId::channel_check_inputs_a) && has_message(MessageId::channel_check_result_a) &&
              has_message(MessageId::channel_check_tick_b) && has_message(MessageId::channel_check_inputs_b) &&
              has_message(MessageId::channel_check_result_b));
// Every input is sent by the train, every other message by the monitor.
constexpr bool inputs_are_the_trains() {
  for (const MessageDescriptor& m : kFrameSet)
    if (is_input_message(m.id) != (m.sender == "Train")) return false;
  return true;
}
static_assert(inputs_are_the_trains(), "kInputMessageIds must be exactly the messages the train sends");
}  // namespace detail

// clang-format on
}  // namespace derail::can
