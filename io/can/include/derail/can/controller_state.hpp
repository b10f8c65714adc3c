#pragma once
// CAN controller state from error frames in SocketCAN's encoding (error_frame.hpp): one type for
// every port that reads a bus — the live SocketCAN socket, a replayed candump log, a
// microcontroller's CAN peripheral reporting the same events. Pure decoding: no socket, no heap.
#include <array>
#include <cstdint>

namespace derail::can {

enum class ControllerState : std::uint8_t { active, warning, passive, bus_off };

const char* to_string(ControllerState s) noexcept;

struct ControllerCounters {
  std::uint64_t error_frames{0};          // every error frame seen
  std::uint64_t warning_events{0};        // transitions into warning
  std::uint64_t passive_events{0};        // transitions into error passive
  std::uint64_t bus_off_events{0};        // transitions into bus-off
  std::uint64_t restarts{0};              // CAN_ERR_RESTARTED (controller restarted after bus-off)
  std::uint64_t controller_overflows{0};  // CAN_ERR_CRTL_RX/TX_OVERFLOW (controller buffers)
  std::uint8_t tx_error_counter{0};       // data[6] / data[7] of the last frame that carried them
  std::uint8_t rx_error_counter{0};
};

// Tracks the controller state from the error frames of one interface.
// State rules, per error frame, most severe first:
//   CAN_ERR_BUSOFF                                  -> bus_off
//   CAN_ERR_CRTL with RX/TX_PASSIVE                 -> passive
//   CAN_ERR_CRTL with RX/TX_WARNING                 -> warning
//   CAN_ERR_CRTL with CAN_ERR_CRTL_ACTIVE, or CAN_ERR_RESTARTED -> active
// Frames that carry no state information (other classes, overflow bits only) leave it alone.
class ControllerMonitor {
 public:
  // One error frame: its error class bits (can_id without the error flag) and its data. Returns
  // true when the frame changed the state.
  bool on_error_frame(std::uint32_t error_class, const std::array<std::uint8_t, 8>& data, std::uint8_t dlc) noexcept;
  ControllerState state() const noexcept { return state_; }
  // The DS_Flags bit 6 condition: error passive or bus-off.
  bool degraded() const noexcept { return state_ == ControllerState::passive || state_ == ControllerState::bus_off; }
  const ControllerCounters& counters() const noexcept { return counters_; }
  void reset() noexcept { *this = ControllerMonitor{}; }

 private:
  ControllerState state_{ControllerState::active};
  ControllerCounters counters_{};
};

}  // namespace derail::can
