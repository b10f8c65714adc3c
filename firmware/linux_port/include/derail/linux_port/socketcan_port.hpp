#pragma once
// The monitor on a SocketCAN interface: the input ids filtered in the kernel, frames drained in
// batches every tick (at most the loop's per-tick limit), the controller state from error frames
// (can::ControllerMonitor), the link watched and the socket reopened after an interface restart;
// output frames sent non-blocking, a full queue counted, never waited for.
#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "derail/can/frame_set.hpp"
#include "derail/monitor/frame_port.hpp"
#include "derail/socketcan/can_socket.hpp"

namespace derail::linux_port {

class SocketCanPort final : public monitor::FrameSource, public monitor::FrameSink {
 public:
  // "" or an error naming the interface. `ids`: what the kernel lets in (a paired channel adds the
  // other channel's records); receive_buffer_bytes > 0: the socket's queue (a paired channel's is
  // larger: a frame one channel's queue drops is an input the other consumed).
  std::string open(const std::string& interface, std::span<const std::uint32_t> ids = can::kInputMessageIds,
                   int receive_buffer_bytes = 0);

  std::size_t poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) override;
  bool degraded() const override { return socket_.controller().degraded() || !socket_.link_up(); }
  void send(const monitor::TickFrames& frames, const monitor::TickContext& tick) override;
  std::uint64_t dropped() const override { return dropped_; }

  const socketcan::CanSocket& socket() const { return socket_; }

 private:
  socketcan::CanSocket socket_;
  std::array<socketcan::RawFrame, 64> rx_{};
  std::uint64_t dropped_ = 0;
};

}  // namespace derail::linux_port
