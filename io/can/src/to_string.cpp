// Names of the codec's small enums, for logs and reports.
#include "derail/can/encode_status.hpp"
#include "derail/can/messages.hpp"
#include "derail/can/reject_reason.hpp"

namespace derail::can {

std::string_view to_string(RejectReason reason) {
  switch (reason) {
    case RejectReason::none: return "none";
    case RejectReason::unknown_id: return "unknown_id";
    case RejectReason::wrong_dlc: return "wrong_dlc";
    case RejectReason::crc_mismatch: return "crc_mismatch";
    case RejectReason::counter_repeated: return "counter_repeated";
    case RejectReason::counter_skipped: return "counter_skipped";
    case RejectReason::signal_out_of_range: return "signal_out_of_range";
  }
  return "invalid";
}

std::string_view to_string(EncodeStatus status) {
  switch (status) {
    case EncodeStatus::ok: return "ok";
    case EncodeStatus::clamped: return "clamped";
    case EncodeStatus::not_finite: return "not_finite";
  }
  return "invalid";
}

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

std::string_view to_string(SafeSpeedSource source) {
  switch (source) {
    case SafeSpeedSource::current_speed: return "current_speed";
    case SafeSpeedSource::under_train: return "under_train";
    case SafeSpeedSource::transition: return "transition";
    case SafeSpeedSource::ahead: return "ahead";
  }
  return "invalid";
}

std::string_view label(SafeSpeedSource source) {
  switch (source) {
    case SafeSpeedSource::current_speed: return "current speed (no prediction)";
    case SafeSpeedSource::under_train: return "geometry under the train";
    case SafeSpeedSource::transition: return "transition being followed";
    case SafeSpeedSource::ahead: return "geometry ahead";
  }
  return "invalid";
}

std::string_view to_string(Criterion criterion) {
  switch (criterion) {
    case Criterion::en14363_wheel_dq: return "en14363_wheel_dq";
    case Criterion::en14363_track_shift: return "en14363_track_shift";
    case Criterion::japanese_duration: return "japanese_duration";
    case Criterion::fra_wheel_lv: return "fra_wheel_lv";
    case Criterion::fra_truck_side_lv: return "fra_truck_side_lv";
    case Criterion::fra_axle_lateral: return "fra_axle_lateral";
    case Criterion::fra_wheel_unloading: return "fra_wheel_unloading";
    case Criterion::weinstock_axle_sum: return "weinstock_axle_sum";
  }
  return "invalid";
}

std::string_view label(Criterion criterion) {
  switch (criterion) {
    case Criterion::en14363_wheel_dq: return "EN 14363 Y/Q 2 m";
    case Criterion::en14363_track_shift: return "EN 14363 track shift";
    case Criterion::japanese_duration: return "Y/Q duration";
    case Criterion::fra_wheel_lv: return "FRA wheel L/V";
    case Criterion::fra_truck_side_lv: return "FRA truck side L/V";
    case Criterion::fra_axle_lateral: return "FRA net axle L/V";
    case Criterion::fra_wheel_unloading: return "FRA wheel unloading";
    case Criterion::weinstock_axle_sum: return "Weinstock axle sum";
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

std::string_view to_string(MonitorFault fault) {
  switch (fault) {
    case MonitorFault::none: return "none";
    case MonitorFault::curving_map_rejected: return "curving_map_rejected";
    case MonitorFault::configuration_rejected: return "configuration_rejected";
  }
  return "invalid";
}

std::string_view label(MonitorFault fault) {
  switch (fault) {
    case MonitorFault::none: return "none";
    case MonitorFault::curving_map_rejected: return "curving map rejected";
    case MonitorFault::configuration_rejected: return "configuration rejected";
  }
  return "invalid";
}

}  // namespace derail::can
