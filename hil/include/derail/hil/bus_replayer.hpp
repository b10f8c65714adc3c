#pragma once
// Replays candump frames onto a SocketCAN interface with their logged timing.
//
// Absolute-time scheduling: frame k goes at start + (t_k - t_0) (clock_nanosleep TIMER_ABSTIME
// on CLOCK_MONOTONIC); every frame due at a wake-up goes in one sendmmsg, because each syscall
// is expensive inside user-mode Linux and a 10 000 frames/s storm must keep up. Error frames go
// as error frames (CAN_ERR_FLAG; vcan accepts them), remote frames as remote frames. CAN FD
// frames are skipped and counted (the socket is classic CAN, as the monitor's bus).
// Bus actions (interface down/up) run at their times in the same schedule: one ioctl
// (SIOCSIFFLAGS, needs CAP_NET_ADMIN, i.e. root of the UML guest), no process start, so they
// cost the frames around them microseconds. At equal times an action goes first: a frame
// logged at the instant of iface_down is not delivered, one at the instant of iface_up is.
// While the interface is down the kernel refuses frames (ENETDOWN): counted as send failures.
// EAGAIN / ENOBUFS are retried after a short pause, then counted as send failures.
// The timing error of each frame is (time the send call returned) - (scheduled time).
//
// With a DdsSampleSink, the frames it routes to DDS are published through it at their times
// instead of going on CAN (run_live's dds_inputs).
//
// replay() allocates only up front (the plan, the error samples), never in its loop.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "derail/candump/logged_frame.hpp"
#include "derail/hil/bus_action.hpp"
#include "derail/hil/replay_timing.hpp"
#include "derail/socketcan/can_socket.hpp"

namespace derail::hil {

enum class FrameRoute : std::uint8_t { can, dds, drop };

// Where input frames go instead of CAN (DdsInputFeeder).
class DdsSampleSink {
 public:
  virtual ~DdsSampleSink() = default;
  virtual FrameRoute route(std::size_t frame_index) const noexcept = 0;
  // Publishes the sample of a frame routed to dds; false if the write failed.
  virtual bool publish(std::size_t frame_index, std::int64_t now_monotonic_ns) noexcept = 0;
};

struct ReplayOptions {
  std::size_t loops = 1;               // the log replayed this many times, back to back
  std::size_t max_batch_frames = 256;  // frames per sendmmsg
  int busy_retries = 200;              // EAGAIN/ENOBUFS retries of one frame before it counts as failed
  std::int64_t retry_pause_ns = 100'000;
  DdsSampleSink* dds = nullptr;
};

struct ReplayReport {
  ReplayTiming timing;                   // CAN frames and DDS samples together
  std::uint64_t can_frames_sent = 0;
  std::uint64_t dds_samples_sent = 0;
  std::uint64_t busy_retries = 0;        // EAGAIN / ENOBUFS seen (each retried)
  std::uint64_t interface_down_failures = 0;  // of send_failures: ENETDOWN
  std::uint64_t skipped_fd_frames = 0;
  std::uint64_t dropped_frames = 0;      // routed to drop by the DDS sink
  std::uint64_t actions_done = 0;
  std::uint64_t action_failures = 0;
  std::string first_error;               // the first send or action failure, for the report
  ReplayTimeBase time_base;
  std::int64_t duration_ns = 0;          // from the start instant to the last send
};

// Both clocks now (monotonic read on each side of the realtime read, midpoint kept).
ReplayTimeBase time_base_starting_in(std::int64_t lead_ns, std::int64_t log_t0_ns);

class BusReplayer {
 public:
  // A CAN_RAW socket on iface for sending (it receives nothing).
  socketcan::Error open(std::string_view iface);
  // Replays frames (and actions, in the log's time base) from base.start_monotonic_ns; frames
  // logged before t_0 = frames[0].time_ns go first. Returns when the last one is sent.
  ReplayReport replay(std::span<const candump::LoggedFrame> frames, std::span<const BusAction> actions,
                      const ReplayTimeBase& base, const ReplayOptions& options = {});
  std::string_view interface_name() const { return socket_.interface_name(); }

 private:
  socketcan::CanSocket socket_;
};

}  // namespace derail::hil
