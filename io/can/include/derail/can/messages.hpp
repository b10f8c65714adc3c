#pragma once
// The frame set's messages as typed values in physical units, in the monitor core's vocabulary
// (derail/monitor: levels, reasons, sources, faults, status flags; the codec carries their values). `counter` is the
// E2E alive counter: filled on decode, taken mod 16 on encode (E2eCounter keeps a sender's sequence).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/monitor_fault.hpp"
#include "derail/monitor/pair_role.hpp"
#include "derail/monitor/safe_speed_source.hpp"
#include "derail/monitor/status_flags.hpp"

namespace derail::can {

// Wheel index 2*(wheelset-1) + side (side 0 left, 1 right): 0 = 1L ... 7 = 4R; 15 = none.
inline constexpr std::uint8_t kWheelCount = 8;
inline constexpr std::uint8_t kNoWheel = 15;

// 0x110, input.
struct VehicleMotion {
  double speed_kmh = 0;
  double accel_mps2 = 0;
  bool valid = false;
  std::uint8_t counter = 0;

  friend bool operator==(const VehicleMotion&, const VehicleMotion&) = default;
};

// 0x120, input. Curvature positive = left-hand curve; cant = raise of the outer rail.
struct TrackGeometry {
  double curvature_per_m = 0;
  double cant_mm = 0;
  bool valid = false;
  std::uint8_t counter = 0;

  friend bool operator==(const TrackGeometry&, const TrackGeometry&) = default;
};

// 0x121, input: the next geometry, distance_m ahead.
struct TrackPreview {
  double distance_m = 0;
  double curvature_per_m = 0;
  double cant_mm = 0;
  std::uint8_t counter = 0;

  friend bool operator==(const TrackPreview&, const TrackPreview&) = default;
};

// 0x122, input: the track quality class of the section the train is on, a class code as the
// monitor core defines them (derail/monitor/track_quality.hpp; the codec carries the byte).
struct TrackQuality {
  std::uint8_t quality_class = 0;
  std::uint8_t counter = 0;

  friend bool operator==(const TrackQuality&, const TrackQuality&) = default;
};

// 0x210, output every tick.
struct DerailmentStatus {
  monitor::AlertLevel level = monitor::AlertLevel::normal;
  double dq_max = 0;
  std::uint8_t wheel = kNoWheel;
  std::uint16_t flags = 0;  // monitor::status_flag bits
  double dq_limit = 0;
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentStatus&, const DerailmentStatus&) = default;
};

// 0x211: Y/Q of wheels 1L, 1R, 2L, 2R.
struct DerailmentWheelsA {
  std::array<double, 4> dq{};
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentWheelsA&, const DerailmentWheelsA&) = default;
};

// 0x212: Y/Q of wheels 3L, 3R, 4L, 4R.
struct DerailmentWheelsB {
  std::array<double, 4> dq{};
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentWheelsB&, const DerailmentWheelsB&) = default;
};

// 0x213: sum of lateral forces per axle 1..4.
struct AxleForces {
  std::array<double, 4> sum_y_kN{};
  std::uint8_t counter = 0;

  friend bool operator==(const AxleForces&, const AxleForces&) = default;
};

// 0x214, every tick: which criteria are exceeded, and the worst processed value of the four Y/Q
// criteria (over the wheels, or the truck sides).
struct DerailmentCriteriaA {
  std::uint8_t exceeded = 0;      // monitor::criterion_bit() of each criterion exceeded now
  double wheel_dq_2m = 0;         // EN 14363 (Y/Q) 2 m mean
  double wheel_dq_sustained = 0;  // Japanese: Y/Q sustained over the duration
  double wheel_lv_5ft = 0;        // FRA single-wheel L/V sustained over 5 ft
  double truck_side_lv_5ft = 0;   // FRA truck-side L/V sustained over 5 ft
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentCriteriaA&, const DerailmentCriteriaA&) = default;
};

// 0x215, every tick: the worst processed value of the axle and unloading criteria, and the
// largest wheel unloading of the tick.
struct DerailmentCriteriaB {
  double track_shift_kN = 0;       // EN 14363 |(Sum Y) 2 m|
  double axle_lateral_ratio = 0;   // FRA |Sum Y| / P0 sustained over 5 ft
  double wheel_unloading_5ft = 0;  // FRA (Q0 - Q) / Q0 sustained over 5 ft
  double weinstock_sum = 0;        // Weinstock Sum |L/V| sustained over 5 ft
  double unloading_max = 0;        // largest (Q0 - Q) / Q0 of the tick (the alert levels' unloading)
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentCriteriaB&, const DerailmentCriteriaB&) = default;
};

// 0x231: the limits in force (the alert levels' Y/Q thresholds and the criteria's limits that
// depend on the configuration, the vehicle or the contact), rounded to the signal resolution.
// At the first tick, then every second and whenever one changes at that resolution.
struct DerailmentLimits {
  double caution_dq = 0;
  double warning_dq = 0;
  double critical_dq = 0;      // the critical limit in force: min(critical_dq, Nadal) when configured
  double wheel_nadal = 0;      // FRA single-wheel limit (Nadal, mu 0.5), the lowest over the wheels
  double weinstock_limit = 0;  // Weinstock's, the lowest over the axles
  double track_shift_kN = 0;   // alpha (10 + P0/3)
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentLimits&, const DerailmentLimits&) = default;
};

// 0x232: the track quality class in force (whose estimated maxima the prediction and the advisory
// use). At the first tick, then every second and whenever it changes. Counts above 65535 are
// clamped on encode.
struct TrackQualityInForce {
  std::uint8_t quality_class = 0;
  bool from_bus = false;              // false: the configured class; true: the last TrackQuality received
  bool not_held = false;              // the map does not hold it: the envelope of the held classes is used
  std::uint32_t not_held_frames = 0;  // TrackQuality frames with a class not held, since start
  std::uint8_t counter = 0;

  friend bool operator==(const TrackQualityInForce&, const TrackQualityInForce&) = default;
};

// 0x220, on every level change and at 10 Hz (the driver advisory is always on the bus).
struct DerailmentAlert {
  monitor::AlertLevel level = monitor::AlertLevel::normal;
  double dq = 0;
  std::uint8_t wheel = kNoWheel;
  monitor::AlertReason reason = monitor::AlertReason::dq_now;
  std::optional<double> time_to_limit_s;  // nullopt = none (raw 255); values up to 25.4 s
  double safe_speed_kmh = 0;              // 0.1 km/h resolution
  monitor::SafeSpeedSource safe_speed_source = monitor::SafeSpeedSource::current_speed;
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentAlert&, const DerailmentAlert&) = default;
};

// 0x230, 1 Hz. Counts above 65535 are clamped on encode.
struct MonitorHealth {
  std::uint32_t overruns = 0;
  std::uint32_t cycle_max_us = 0;
  std::uint32_t rejected_frames = 0;
  std::uint8_t counter = 0;
  monitor::MonitorFault fault = monitor::MonitorFault::none;  // MH_Fault, bits 12..15

  friend bool operator==(const MonitorHealth&, const MonitorHealth&) = default;
};

// A paired channel's per-tick record (monitor::ChannelCheck) as three frames, sent in this order every tick, each
// with the tick number mod 16 as its counter. One layout per frame for both channels: `sender` picks the id on
// encode (channel A, the master: 0x240..0x242; channel B, the checker: 0x244..0x246) and is set from the id on
// decode.

// 0x240 / 0x244. The counts are 10 bits: more than 1023 is clamped and reported (a record must not saturate).
struct ChannelCheckTick {
  monitor::PairRole sender = monitor::PairRole::master;
  std::uint16_t input_count = 0;
  std::uint16_t previous_input_count = 0;
  std::uint32_t tick = 0;
  std::uint8_t counter = 0;

  friend bool operator==(const ChannelCheckTick&, const ChannelCheckTick&) = default;
};

// 0x241 / 0x245.
struct ChannelCheckInputs {
  monitor::PairRole sender = monitor::PairRole::master;
  std::uint32_t inputs_digest = 0;
  std::uint16_t report_hash_low = 0;  // bits 0..15 of the report hash
  std::uint8_t counter = 0;

  friend bool operator==(const ChannelCheckInputs&, const ChannelCheckInputs&) = default;
};

// 0x242 / 0x246.
struct ChannelCheckResult {
  monitor::PairRole sender = monitor::PairRole::master;
  std::uint16_t report_hash_high = 0;  // bits 16..31 of the report hash
  std::uint32_t state_hash = 0;
  std::uint8_t counter = 0;

  friend bool operator==(const ChannelCheckResult&, const ChannelCheckResult&) = default;
};

}  // namespace derail::can
