#pragma once
// Between log frames and the codec's classic CanFrame (11-bit id, DLC, 8 bytes). The monitor's
// bus is classic CAN: FD, remote, error and extended-id frames are reported as not convertible
// (a replayer skips or counts them) rather than silently truncated.
#include <cstdint>
#include <string_view>

#include "derail/can/can_frame.hpp"
#include "derail/candump/logged_frame.hpp"

namespace derail::candump {

enum class ConversionError : std::uint8_t {
  none,
  fd_unsupported,  // CAN FD frame: the frame set is classic CAN
  remote_frame,    // no payload to decode
  error_frame,     // bus state, not a message
  extended_id,     // CanFrame has no IDE bit; the frame set uses 11-bit ids
};

std::string_view to_string(ConversionError error);

struct CanFrameConversion {
  ConversionError error = ConversionError::none;
  can::CanFrame frame;  // set when error == none
  bool ok() const { return error == ConversionError::none; }
};

CanFrameConversion to_can_frame(const LoggedFrame& frame);

// A classic standard data frame; the id is masked to 11 bits and the DLC clamped to 8.
LoggedFrame from_can_frame(const can::CanFrame& frame, std::int64_t time_ns, const InterfaceName& iface,
                           Direction direction = Direction::unspecified);

}  // namespace derail::candump
