#include "derail/candump/frame_check.hpp"

#include <array>

#include "enum_text.hpp"

namespace derail::candump {

namespace {

// Indexed by the error's value (enum_text).
constexpr std::array<std::string_view, 11> kErrorTexts{
    "no error",
    "negative timestamp",
    "interface name is empty",
    "id out of range for its format",
    "data length out of range",
    "CAN FD frames cannot be remote frames",
    "error frames cannot be CAN FD",
    "error frames have no extended flag",
    "FD flags must be one nibble, on FD frames only",
    "raw DLC must be 9..15, on classic 8-byte frames only",
    "non-zero data byte past the length",
};

}  // namespace

std::string_view to_string(FrameError error) {
  return enum_text<FrameError::data_past_length>(kErrorTexts, error, "unknown frame error");
}

FrameError check_frame(const LoggedFrame& f) {
  if (f.time_ns < 0) return FrameError::negative_time;
  if (f.iface.view().empty()) return FrameError::empty_interface;
  const std::uint32_t max_id = (f.extended || f.kind == FrameKind::error) ? kMaxExtendedId : kMaxStandardId;
  if (f.id > max_id) return FrameError::id_out_of_range;
  if (f.kind == FrameKind::error) {
    if (f.fd) return FrameError::error_fd;
    if (f.extended) return FrameError::error_extended;
  }
  if (f.kind == FrameKind::remote && f.fd) return FrameError::remote_fd;
  if (f.len > (f.fd ? kMaxFdDataLength : kMaxClassicDataLength)) return FrameError::length_out_of_range;
  if (f.fd_flags > 0xF || (!f.fd && f.fd_flags != 0)) return FrameError::bad_fd_flags;
  if (f.raw_dlc != 0 &&
      (f.raw_dlc < 9 || f.raw_dlc > 15 || f.fd || f.len != kMaxClassicDataLength || f.kind == FrameKind::error)) {
    return FrameError::bad_raw_dlc;
  }
  // Remote frames carry no data: every byte must be zero.
  const std::size_t used = f.kind == FrameKind::remote ? 0 : f.len;
  for (std::size_t i = used; i < f.data.size(); ++i) {
    if (f.data[i] != 0) return FrameError::data_past_length;
  }
  return FrameError::none;
}

}  // namespace derail::candump
