#include "derail/monitor/alert_level.hpp"

#include "names.hpp"

namespace derail::monitor {
namespace {

constexpr std::array<std::string_view, kAlertLevels.size()> kLevelNames{"normal", "caution", "warning", "critical"};
constexpr std::array<std::string_view, kAlertReasons.size()> kReasonNames{
    "dq_now",          "dq_predicted_ahead", "wheel_lift",  "inputs_lost",
    "wheel_unloading", "track_shift_force",  "model_fault", "channel_disagreement"};
// The value table of DA_Reason in io/derail.dbc.
constexpr std::array<std::string_view, kAlertReasons.size()> kReasonLabels{
    "Y/Q now",         "Y/Q predicted ahead", "wheel lift",  "inputs lost",
    "wheel unloading", "track-shift force",   "model fault", "channel disagreement"};

}  // namespace

std::string_view to_string(AlertLevel level) { return names::of(kLevelNames, level); }
std::string_view to_string(AlertReason reason) { return names::of(kReasonNames, reason); }
std::string_view label(AlertReason reason) { return names::of(kReasonLabels, reason); }
std::optional<AlertLevel> alert_level_from_string(std::string_view name) {
  return names::parse<AlertLevel>(kLevelNames, name);
}
std::optional<AlertReason> alert_reason_from_string(std::string_view name) {
  return names::parse<AlertReason>(kReasonNames, name);
}

}  // namespace derail::monitor
