#pragma once
// The alert's level and reason: the core's words for what it tells the train. The transports carry
// them as they are (CAN DA_Level / DA_Reason, the DDS alert sample); their values are the wire's.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace derail::monitor {

enum class AlertLevel : std::uint8_t { normal = 0, caution = 1, warning = 2, critical = 3 };

// Values 0..3 are those of the first frame set; later reasons are appended, so a receiver of the
// old table never reads a new reason as another old one.
enum class AlertReason : std::uint8_t {
  dq_now = 0,                // a processed Y/Q (or a Y/Q criterion driving the alert) at its limit
  dq_predicted_ahead = 1,    // the prediction for the previewed geometry reaches caution
  wheel_lift = 2,            // a wheel lifted (Q <= 0): critical
  inputs_lost = 3,           // speed or geometry stale, position untrusted, or a non-finite value
  wheel_unloading = 4,       // a wheel unloaded (dQ/Q0) to its caution or warning threshold, not lifted
  track_shift_force = 5,     // an axle's lateral force (track-shift criteria) at its limit
  model_fault = 6,           // the vehicle model reset (its state left the rails or its validity): warning, latched
                             // if it resets again within the latch time (docs/criteria.md)
  channel_disagreement = 7,  // the two channels of a pair disagreed (docs/safety.md): latched until restart
};

inline constexpr std::array<AlertLevel, 4> kAlertLevels{AlertLevel::normal, AlertLevel::caution, AlertLevel::warning,
                                                        AlertLevel::critical};
// Every reason, in DA_Reason order.
inline constexpr std::array<AlertReason, 8> kAlertReasons{
    AlertReason::dq_now,      AlertReason::dq_predicted_ahead,  AlertReason::wheel_lift,
    AlertReason::inputs_lost, AlertReason::wheel_unloading,     AlertReason::track_shift_force,
    AlertReason::model_fault, AlertReason::channel_disagreement};

// Identifiers ("caution", "dq_now"), as configuration and scenario files spell them.
std::string_view to_string(AlertLevel level);
std::string_view to_string(AlertReason reason);
// As a driver reads them: the value table of io/derail.dbc ("Y/Q now", ...).
std::string_view label(AlertReason reason);

// The level an identifier names, or nullopt (the one parser of level names).
std::optional<AlertLevel> alert_level_from_string(std::string_view name);
std::optional<AlertReason> alert_reason_from_string(std::string_view name);

}  // namespace derail::monitor
