#pragma once
// Records the frames on a SocketCAN interface, with their kernel receive times (SO_TIMESTAMPNS
// through CanSocket), in its own thread: start() before a replay, stop() after it.
//
// By default only the monitor's outputs are kept: standard data frames 0x200..0x2FF
// (io/derail.dbc: DerailmentStatus 0x210 .. MonitorHealth 0x230), filtered in the kernel so a
// storm of input frames costs the recorder nothing. all_frames keeps every data, remote and
// error frame (every error class).
// frames() gives them in the input log's time base (rx - start_realtime + t_0); write them with
// candump::write_log_atomically.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/hil/replay_timing.hpp"
#include "derail/socketcan/can_socket.hpp"

namespace derail::hil {

inline constexpr std::uint32_t kMonitorOutputIdFirst = 0x200;
inline constexpr std::uint32_t kMonitorOutputIdLast = 0x2FF;

struct RecorderOptions {
  std::string iface = "vcan0";
  bool all_frames = false;
  int receive_buffer_bytes = 4 << 20;      // a 10 000 frames/s storm between two wake-ups
  std::size_t reserve_frames = 1U << 16;   // grows beyond, off any real-time path
};

struct RecorderCounts {
  std::uint64_t frames = 0;           // kept
  std::uint64_t error_frames = 0;     // of frames
  std::uint64_t queue_drops = 0;      // lost in the socket queue (SO_RXQ_OVFL)
  std::uint64_t receive_errors = 0;
};

class BusRecorder {
 public:
  BusRecorder() = default;
  ~BusRecorder();
  BusRecorder(const BusRecorder&) = delete;
  BusRecorder& operator=(const BusRecorder&) = delete;

  // Opens the socket (frames are kept from here on) and starts the thread.
  socketcan::Error start(const RecorderOptions& options);
  // Stops the thread after draining what is queued; idempotent.
  void stop();
  bool running() const { return thread_.joinable(); }

  // After stop(): the frames in the input log's time base, logged as interface log_iface.
  // Frames that would fall before time 0 of that base (received long before the replay of a
  // log that starts near 0) cannot be logged and are left out, counted in *left_out.
  std::vector<candump::LoggedFrame> frames(const ReplayTimeBase& base, const candump::InterfaceName& log_iface,
                                           std::uint64_t* left_out = nullptr) const;
  RecorderCounts counts() const;

 private:
  void run();

  socketcan::CanSocket socket_;
  std::vector<socketcan::RawFrame> raw_;  // touched by the thread only until stop()
  std::atomic<bool> stop_requested_{false};
  std::thread thread_;
  RecorderCounts counts_{};
};

// A received frame as a log line's frame (kind, id, flags, data), time converted.
candump::LoggedFrame to_logged_frame(const socketcan::RawFrame& frame, const ReplayTimeBase& base,
                                     const candump::InterfaceName& log_iface);

}  // namespace derail::hil
