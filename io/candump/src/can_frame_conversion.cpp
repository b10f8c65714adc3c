#include "derail/candump/can_frame_conversion.hpp"

#include <algorithm>
#include <array>

#include "enum_text.hpp"

namespace derail::candump {

namespace {

// Indexed by the error's value (enum_text).
constexpr std::array<std::string_view, 5> kErrorTexts{
    "no error",
    "CAN FD frame: the monitor uses classic CAN only",
    "remote frame carries no data",
    "error frame is not a message",
    "extended (29-bit) id: the frame set uses 11-bit ids",
};

}  // namespace

std::string_view to_string(ConversionError error) {
  return enum_text<ConversionError::extended_id>(kErrorTexts, error, "unknown conversion error");
}

CanFrameConversion to_can_frame(const LoggedFrame& f) {
  CanFrameConversion r;
  if (f.kind == FrameKind::error) {
    r.error = ConversionError::error_frame;
  } else if (f.fd) {
    r.error = ConversionError::fd_unsupported;
  } else if (f.kind == FrameKind::remote) {
    r.error = ConversionError::remote_frame;
  } else if (f.extended) {
    r.error = ConversionError::extended_id;
  } else {
    r.frame.id = f.id;
    r.frame.dlc = std::min(f.len, kMaxClassicDataLength);
    std::copy_n(f.data.begin(), r.frame.dlc, r.frame.data.begin());
  }
  return r;
}

LoggedFrame from_can_frame(const can::CanFrame& frame, std::int64_t time_ns, const InterfaceName& iface,
                           Direction direction) {
  LoggedFrame f;
  f.time_ns = time_ns;
  f.iface = iface;
  f.id = frame.id & kMaxStandardId;
  f.len = std::min(frame.dlc, kMaxClassicDataLength);
  std::copy_n(frame.data.begin(), f.len, f.data.begin());
  f.direction = direction;
  return f;
}

}  // namespace derail::candump
