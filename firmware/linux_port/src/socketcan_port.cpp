#include "derail/linux_port/socketcan_port.hpp"

namespace derail::linux_port {

std::string SocketCanPort::open(const std::string& interface, std::span<const std::uint32_t> ids,
                                int receive_buffer_bytes) {
  socketcan::Options options;
  options.receive_buffer_bytes = receive_buffer_bytes;
  if (const socketcan::Error e = socket_.open(interface, ids, options); !e.ok()) return e.message();
  return "";
}

std::size_t SocketCanPort::poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) {
  if (!socket_.link_up() || socket_.needs_reopen()) {
    if (socket_.needs_reopen())
      (void)socket_.reopen();
    else
      (void)socket_.check_link();
  }
  std::size_t delivered = 0;
  for (std::size_t taken = 0; taken < max_frames;) {
    const socketcan::DrainResult d = socket_.drain(rx_);
    taken += d.count;
    for (std::size_t i = 0; i < d.count; ++i) {
      const socketcan::RawFrame& f = rx_[i];
      if (f.error_frame) continue;  // the socket's controller monitor has taken it
      can::CanFrame cf;
      cf.id = f.id;
      cf.dlc = f.dlc;
      cf.data = f.data;
      to.receive(cf, now_ns);
      ++delivered;
    }
    if (d.count < rx_.size()) break;
  }
  return delivered;
}

void SocketCanPort::send(const monitor::TickFrames& frames, const monitor::TickContext&) {
  for (int i = 0; i < frames.count; ++i) {
    const can::CanFrame& f = frames.frame[static_cast<unsigned>(i)];
    socketcan::RawFrame r;
    r.id = f.id;
    r.dlc = f.dlc;
    r.data = f.data;
    if (socket_.send(r) != socketcan::Status::ok) ++dropped_;
  }
}

}  // namespace derail::linux_port
