#pragma once
// The frame set's messages as typed values in physical units. `counter` is the E2E alive
// counter: filled on decode, taken mod 16 on encode (E2eCounter keeps a sender's sequence).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace derail::can {

enum class AlertLevel : std::uint8_t { normal = 0, caution = 1, warning = 2, critical = 3 };
// DA_Reason. Values 0..3 are those of the first frame set; the later ones are appended, so a
// receiver of the old table never reads a new reason as another old one.
enum class AlertReason : std::uint8_t {
  dq_now = 0,              // a processed Y/Q (or a Y/Q criterion driving the alert) at its limit
  dq_predicted_ahead = 1,  // the prediction for the previewed geometry reaches caution
  wheel_lift = 2,          // a wheel lifted (Q <= 0): critical
  inputs_lost = 3,         // speed or geometry stale, position untrusted, or a non-finite value
  wheel_unloading = 4,     // a wheel unloaded (dQ/Q0) to its caution or warning threshold, not lifted
  track_shift_force = 5,   // an axle's lateral force (track-shift criteria) at its limit
  model_fault = 6,         // the vehicle model reset (its state left the rails or its validity): warning, latched
                           // if it resets again within the latch time (docs/criteria.md)
};

// MH_Fault: why a monitor refused to start. It then sends one MonitorHealth carrying the fault and
// no status frames (a microcontroller image has no other way to say it to the bus).
enum class MonitorFault : std::uint8_t {
  none = 0,
  curving_map_rejected = 1,    // the map is damaged or was built for another vehicle or transition
  configuration_rejected = 2,  // the settings block is damaged or invalid
};

// Every reason, in DA_Reason order.
inline constexpr std::array<AlertReason, 7> kAlertReasons{
    AlertReason::dq_now,      AlertReason::dq_predicted_ahead, AlertReason::wheel_lift,
    AlertReason::inputs_lost, AlertReason::wheel_unloading,    AlertReason::track_shift_force,
    AlertReason::model_fault};

// DA_SafeSpeedSource: which geometry limits DA_SafeSpeedKmh (the lowest of the safe speeds for the
// geometry under each wheelset, through the transition being followed, and for the previewed one).
enum class SafeSpeedSource : std::uint8_t {
  current_speed = 0,  // no curving map (prediction off): DA_SafeSpeedKmh is the current speed
  under_train = 1,    // the geometry under one of the wheelsets now
  transition = 2,     // the transition the track follower is going through, up to its end
  ahead = 3,          // the previewed geometry ahead
};
inline constexpr std::array<SafeSpeedSource, 4> kSafeSpeedSources{
    SafeSpeedSource::current_speed, SafeSpeedSource::under_train, SafeSpeedSource::transition, SafeSpeedSource::ahead};

// The derailment criteria the monitor evaluates side by side, every tick (docs/criteria.md); the
// value is the criterion's bit in CA_Exceeded. Each has its own processing and limit.
enum class Criterion : std::uint8_t {
  en14363_wheel_dq = 0,     // EN 14363: (Y/Q) 2 m sliding mean per wheel >= 0.8
  en14363_track_shift = 1,  // EN 14363 (Prud'homme): |(Sum Y) 2 m| per axle >= alpha (10 + P0/3) kN
  japanese_duration = 2,    // Japanese practice: Y/Q >= 0.8 sustained for 0.05 s
  fra_wheel_lv = 3,         // FRA: single-wheel L/V >= Nadal (mu 0.5) over 5 ft
  fra_truck_side_lv = 4,    // FRA: truck-side L/V (Sum L / Sum V of one side of a bogie) >= 0.6 over 5 ft
  fra_axle_lateral = 5,     // FRA: net axle lateral force >= 0.5 x static axle load over 5 ft
  fra_wheel_unloading = 6,  // FRA: vertical wheel force <= 10 % of static (unloading >= 0.9) over 5 ft
  weinstock_axle_sum = 7,   // Weinstock: Sum |L/V| of an axle >= Nadal(flanging wheel) + mu, over 5 ft
};
inline constexpr std::size_t kCriterionCount = 8;
inline constexpr std::array<Criterion, kCriterionCount> kCriteria{
    Criterion::en14363_wheel_dq,  Criterion::en14363_track_shift, Criterion::japanese_duration,
    Criterion::fra_wheel_lv,      Criterion::fra_truck_side_lv,   Criterion::fra_axle_lateral,
    Criterion::fra_wheel_unloading, Criterion::weinstock_axle_sum};
constexpr std::uint8_t criterion_bit(Criterion c) { return static_cast<std::uint8_t>(1U << static_cast<unsigned>(c)); }

// Identifiers ("dq_now", ...), as configuration and scenario files spell them.
std::string_view to_string(AlertLevel level);
std::string_view to_string(AlertReason reason);
std::string_view to_string(MonitorFault fault);
std::string_view to_string(SafeSpeedSource source);
std::string_view to_string(Criterion criterion);
// As a driver reads them: the value tables of io/derail.dbc ("Y/Q now", "curving map rejected", ...).
std::string_view label(AlertReason reason);
std::string_view label(MonitorFault fault);
std::string_view label(SafeSpeedSource source);
std::string_view label(Criterion criterion);

// Wheel index 2*(wheelset-1) + side (side 0 left, 1 right): 0 = 1L ... 7 = 4R; 15 = none.
inline constexpr std::uint8_t kWheelCount = 8;
inline constexpr std::uint8_t kNoWheel = 15;

// DS_Flags bits.
namespace status_flag {
inline constexpr std::uint16_t speed_input_stale = 1U << 0;
inline constexpr std::uint16_t track_input_stale = 1U << 1;
inline constexpr std::uint16_t frames_rejected_last_second = 1U << 2;
inline constexpr std::uint16_t model_reset = 1U << 3;
inline constexpr std::uint16_t wheel_lift = 1U << 4;
inline constexpr std::uint16_t flange_contact = 1U << 5;
inline constexpr std::uint16_t can_error_passive_or_bus_off = 1U << 6;
inline constexpr std::uint16_t dds_input_lost = 1U << 7;
inline constexpr std::uint16_t tick_overrun = 1U << 8;
// The track quality class in force is not held by the curving map (QF_NotHeld): an input error.
inline constexpr std::uint16_t track_quality_not_held = 1U << 9;
inline constexpr std::uint16_t all = 0x3FF;
}  // namespace status_flag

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
  AlertLevel level = AlertLevel::normal;
  double dq_max = 0;
  std::uint8_t wheel = kNoWheel;
  std::uint16_t flags = 0;  // status_flag bits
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
  std::uint8_t exceeded = 0;       // criterion_bit() of each criterion exceeded now
  double wheel_dq_2m = 0;          // EN 14363 (Y/Q) 2 m mean
  double wheel_dq_sustained = 0;   // Japanese: Y/Q sustained over the duration
  double wheel_lv_5ft = 0;         // FRA single-wheel L/V sustained over 5 ft
  double truck_side_lv_5ft = 0;    // FRA truck-side L/V sustained over 5 ft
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
  double critical_dq = 0;          // the critical limit in force: min(critical_dq, Nadal) when configured
  double wheel_nadal = 0;          // FRA single-wheel limit (Nadal, mu 0.5), the lowest over the wheels
  double weinstock_limit = 0;      // Weinstock's, the lowest over the axles
  double track_shift_kN = 0;       // alpha (10 + P0/3)
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentLimits&, const DerailmentLimits&) = default;
};

// 0x232: the track quality class in force (whose estimated maxima the prediction and the advisory
// use). At the first tick, then every second and whenever it changes. Counts above 65535 are
// clamped on encode.
struct TrackQualityInForce {
  std::uint8_t quality_class = 0;
  bool from_bus = false;             // false: the configured class; true: the last TrackQuality received
  bool not_held = false;             // the map does not hold it: the envelope of the held classes is used
  std::uint32_t not_held_frames = 0; // TrackQuality frames with a class not held, since start
  std::uint8_t counter = 0;

  friend bool operator==(const TrackQualityInForce&, const TrackQualityInForce&) = default;
};

// 0x220, on every level change and at 10 Hz (the driver advisory is always on the bus).
struct DerailmentAlert {
  AlertLevel level = AlertLevel::normal;
  double dq = 0;
  std::uint8_t wheel = kNoWheel;
  AlertReason reason = AlertReason::dq_now;
  std::optional<double> time_to_limit_s;  // nullopt = none (raw 255); values up to 25.4 s
  double safe_speed_kmh = 0;              // 0.1 km/h resolution
  SafeSpeedSource safe_speed_source = SafeSpeedSource::current_speed;
  std::uint8_t counter = 0;

  friend bool operator==(const DerailmentAlert&, const DerailmentAlert&) = default;
};

// 0x230, 1 Hz. Counts above 65535 are clamped on encode.
struct MonitorHealth {
  std::uint32_t overruns = 0;
  std::uint32_t cycle_max_us = 0;
  std::uint32_t rejected_frames = 0;
  std::uint8_t counter = 0;
  MonitorFault fault = MonitorFault::none;  // MH_Fault, bits 12..15

  friend bool operator==(const MonitorHealth&, const MonitorHealth&) = default;
};

}  // namespace derail::can
