#include "derail/monitor/alert_level.hpp"

namespace derail::monitor {

std::string_view to_string(AlertLevel level) {
  switch (level) {
    case AlertLevel::normal: return "normal";
    case AlertLevel::caution: return "caution";
    case AlertLevel::warning: return "warning";
    case AlertLevel::critical: return "critical";
  }
  return "invalid";
}

std::string_view to_string(AlertReason reason) {
  switch (reason) {
    case AlertReason::dq_now: return "dq_now";
    case AlertReason::dq_predicted_ahead: return "dq_predicted_ahead";
    case AlertReason::wheel_lift: return "wheel_lift";
    case AlertReason::inputs_lost: return "inputs_lost";
    case AlertReason::wheel_unloading: return "wheel_unloading";
    case AlertReason::track_shift_force: return "track_shift_force";
    case AlertReason::model_fault: return "model_fault";
  }
  return "invalid";
}

std::string_view label(AlertReason reason) {
  switch (reason) {
    case AlertReason::dq_now: return "Y/Q now";
    case AlertReason::dq_predicted_ahead: return "Y/Q predicted ahead";
    case AlertReason::wheel_lift: return "wheel lift";
    case AlertReason::inputs_lost: return "inputs lost";
    case AlertReason::wheel_unloading: return "wheel unloading";
    case AlertReason::track_shift_force: return "track-shift force";
    case AlertReason::model_fault: return "model fault";
  }
  return "invalid";
}

std::optional<AlertLevel> alert_level_from_string(std::string_view name) {
  for (const AlertLevel x : kAlertLevels)
    if (to_string(x) == name) return x;
  return std::nullopt;
}

std::optional<AlertReason> alert_reason_from_string(std::string_view name) {
  for (const AlertReason x : kAlertReasons)
    if (to_string(x) == name) return x;
  return std::nullopt;
}

}  // namespace derail::monitor
