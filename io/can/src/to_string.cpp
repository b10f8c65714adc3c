// Names of the codec's small enums, for logs and reports.
#include "derail/can/encode_status.hpp"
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

}  // namespace derail::can
