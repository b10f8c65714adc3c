#pragma once
// One frame of a candump log, exactly as logged: the timestamp in integer nanoseconds (never a
// double), the interface, and the frame in the kinds candump writes (data, remote, error; classic
// or FD). Plain value type: no heap, trivially copyable, so parsing a line never allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace derail::candump {

// Linux IFNAMSIZ is 16 including the terminating NUL.
inline constexpr std::size_t kMaxInterfaceNameLength = 15;
inline constexpr std::uint8_t kMaxClassicDataLength = 8;
inline constexpr std::uint8_t kMaxFdDataLength = 64;

inline constexpr std::uint32_t kMaxStandardId = 0x7FF;
inline constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFF;  // CAN_EFF_MASK, also CAN_ERR_MASK

// SocketCAN can_id flag bits (linux/can.h), for socketcan_id().
inline constexpr std::uint32_t kCanEffFlag = 0x80000000U;
inline constexpr std::uint32_t kCanRtrFlag = 0x40000000U;
inline constexpr std::uint32_t kCanErrFlag = 0x20000000U;

// CAN FD flags nibble (linux/can.h canfd_frame.flags).
inline constexpr std::uint8_t kCanFdBrs = 0x01;
inline constexpr std::uint8_t kCanFdEsi = 0x02;

enum class FrameKind : std::uint8_t {
  data,    // `123#1122`, `123##1AABB`
  remote,  // `123#R`, `123#R4` (classic only)
  error,   // 8-digit id with CAN_ERR_FLAG: `20000004#0004000000000000`
};

// The optional ` R` / ` T` after the frame (python-can and `candump -x` write it).
enum class Direction : std::uint8_t { unspecified, rx, tx };

// A NUL-padded interface name of at most 15 characters (no whitespace).
class InterfaceName {
 public:
  constexpr InterfaceName() = default;
  // Returns false (and leaves the name empty) if `name` is empty, too long or has whitespace.
  bool assign(std::string_view name);
  std::string_view view() const { return {chars_.data(), size_}; }
  friend constexpr bool operator==(const InterfaceName&, const InterfaceName&) = default;

 private:
  std::array<char, kMaxInterfaceNameLength + 1> chars_{};
  std::uint8_t size_ = 0;
};

struct LoggedFrame {
  std::int64_t time_ns = 0;  // seconds.fraction of the log as integer nanoseconds
  InterfaceName iface;
  FrameKind kind = FrameKind::data;
  // Identifier without flag bits: 11-bit (standard) or 29-bit (extended); for error frames the
  // error class bits (CAN_ERR_MASK), logged as 8 digits with CAN_ERR_FLAG added.
  std::uint32_t id = 0;
  bool extended = false;      // 8-digit id; always false for error frames
  bool fd = false;            // `##` frame; the monitor's bus is classic CAN, see to_can_frame()
  std::uint8_t fd_flags = 0;  // the FD flags nibble (kCanFdBrs, kCanFdEsi), fd only
  // Data length in bytes (0..8 classic, 0..64 FD); for remote frames the requested length.
  std::uint8_t len = 0;
  // Classic frames of 8 bytes may carry a raw DLC 9..15 (`_F` suffix); 0 when absent.
  std::uint8_t raw_dlc = 0;
  Direction direction = Direction::unspecified;
  std::array<std::uint8_t, kMaxFdDataLength> data{};  // bytes past len are zero

  friend bool operator==(const LoggedFrame&, const LoggedFrame&) = default;
};

// The frame's can_id as SocketCAN spells it (flag bits included), for replay onto a socket.
constexpr std::uint32_t socketcan_id(const LoggedFrame& f) {
  switch (f.kind) {
    case FrameKind::error: return kCanErrFlag | (f.id & kMaxExtendedId);
    case FrameKind::remote: return (f.extended ? kCanEffFlag : 0U) | kCanRtrFlag | f.id;
    case FrameKind::data: break;
  }
  return (f.extended ? kCanEffFlag : 0U) | f.id;
}

}  // namespace derail::candump
