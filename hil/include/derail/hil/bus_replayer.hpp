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
// The timing errors are kept as a fixed histogram (TimingHistogram, replay_timing.hpp: 1 µs
// bins below 1 ms, at most 1 % above), not one sample per frame.
//
// Two ways in: replay(frames, actions, ...) plans a whole log held in memory (a scenario, with
// its bus actions and DDS routes); replay(source, span, ...) streams a log of any length from a
// FrameBlockSource, block after block on the same absolute time base (frame k still goes at
// start + (t_k - t_0); the next block is read while the frames of the current one are still
// ahead), its memory a few blocks whatever the log's length.
// Neither allocates in its loop: the whole replay plans up front, the streamed one allocates its
// blocks once.
#include <linux/can.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "derail/candump/frame_stream.hpp"
#include "derail/candump/logged_frame.hpp"
#include "derail/hil/bus_action.hpp"
#include "derail/hil/replay_timing.hpp"
#include "derail/log_port/streamed_log.hpp"
#include "derail/socketcan/can_socket.hpp"
#include "derail/vector_log/log_input.hpp"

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

// Where a replay's CAN frames go: BusReplayer's socket by default; a test's stand-in otherwise.
class CanTransmitter {
 public:
  virtual ~CanTransmitter() = default;
  // Sends frames[0..count) in order without blocking (each was due at due_monotonic_ns[m]): the
  // number sent (the first ones), or -1 with errno set (EAGAIN/ENOBUFS are retried).
  virtual int send(const can_frame* const* frames, const std::int64_t* due_monotonic_ns, std::size_t count) = 0;
  // Sets the interface up or down (bus actions): 0 or an errno.
  virtual int set_up(bool up) = 0;
};

// A log read in blocks, in log order: the streamed replay's input.
class FrameBlockSource {
 public:
  // Up to out.size() next frames into out: the number read, 0 at the end (or on a failure, which
  // the source keeps for its owner to report).
  virtual std::size_t read_block(std::span<candump::LoggedFrame> out) = 0;
  // Back to the first frame (the next loop); false if it cannot.
  virtual bool rewind() = 0;

 protected:
  ~FrameBlockSource() = default;
};

// What a first pass over a log found, for the schedule of a streamed replay (its loops).
// The first pass over a log (its span, its interface, what the clock rule did), as every replay
// scans it (firmware/log_port).
using LogSpan = log_port::LogScan;

// A candump, ASC or BLF log file (by its extension: vector_log::open_log) as a FrameBlockSource:
// checked and opened as every input (candump::LogFile), read through one 64 KiB buffer with the readers' clock rule
// (ReadOptions: a backward timestamp is a line error, a gap over max_gap_ns shortened). scan()
// is the first pass; each rewind() starts the rule afresh, so every pass sees the same times.
class LogBlockSource final : public FrameBlockSource {
 public:
  struct OpenResult;
  static OpenResult open(const std::string& path, const candump::ReadOptions& options = {});

  // Reads the whole log once and rewinds: its span, or false with error() set ("line N: ...",
  // "read error after line N: ...", "no frames": log_port::scan_error_words; an ASC or BLF
  // file's own fault in its terms, "line N: ..." or "byte N: ...").
  bool scan(LogSpan& span);
  std::size_t read_block(std::span<candump::LoggedFrame> out) override;
  bool rewind() override;

  bool failed() const { return !error_.empty(); }
  // Frames handed out by read_block() since open (every loop; the scan not counted).
  std::uint64_t frames_read() const { return frames_read_; }
  const std::string& error() const { return error_; }  // without the file's name
  const std::string& path() const { return path_; }
  const candump::ClockAdjustments& clock_adjustments() const { return stream_->clock_adjustments(); }

 private:
  LogBlockSource(std::unique_ptr<vector_log::LogInput> file, std::string path, const candump::ReadOptions& options);
  std::unique_ptr<vector_log::LogInput> file_;
  std::string path_;
  std::unique_ptr<char[]> buffer_;
  std::unique_ptr<candump::FrameStream> stream_;
  candump::ReadOptions options_;
  std::string error_;
  bool ended_ = false;
  std::uint64_t frames_read_ = 0;
};

struct LogBlockSource::OpenResult {
  std::unique_ptr<LogBlockSource> source;  // null on failure
  std::string error;                       // "cannot open <path>: ...", "refused ...", "byte N: ..."
  bool ok() const { return source != nullptr; }
};

struct ReplayOptions {
  std::size_t loops = 1;               // the log replayed this many times, back to back
  std::size_t max_batch_frames = 256;  // frames per sendmmsg
  int busy_retries = 200;              // EAGAIN/ENOBUFS retries of one frame before it counts as failed
  std::int64_t retry_pause_ns = 100'000;
  DdsSampleSink* dds = nullptr;     // whole replays only
  std::size_t block_frames = 4096;  // streamed replays: frames read at a time
};

struct ReplayReport {
  ReplayTiming timing;  // CAN frames and DDS samples together
  std::uint64_t can_frames_sent = 0;
  std::uint64_t dds_samples_sent = 0;
  std::uint64_t busy_retries = 0;             // EAGAIN / ENOBUFS seen (each retried)
  std::uint64_t interface_down_failures = 0;  // of send_failures: ENETDOWN
  std::uint64_t skipped_fd_frames = 0;
  std::uint64_t dropped_frames = 0;  // routed to drop by the DDS sink
  std::uint64_t actions_done = 0;
  std::uint64_t action_failures = 0;
  std::string first_error;  // the first send or action failure, for the report
  ReplayTimeBase time_base;
  std::int64_t duration_ns = 0;  // from the start instant to the last send
};

// Both clocks now (monotonic read on each side of the realtime read, midpoint kept).
ReplayTimeBase time_base_starting_in(std::int64_t lead_ns, std::int64_t log_t0_ns);

class BusReplayer {
 public:
  BusReplayer();
  ~BusReplayer();
  BusReplayer(const BusReplayer&) = delete;
  BusReplayer& operator=(const BusReplayer&) = delete;
  // A CAN_RAW socket on iface for sending (it receives nothing).
  socketcan::Error open(std::string_view iface);
  // Replays frames (and actions, in the log's time base) from base.start_monotonic_ns; frames
  // logged before t_0 = frames[0].time_ns go first. Returns when the last one is sent.
  ReplayReport replay(std::span<const candump::LoggedFrame> frames, std::span<const BusAction> actions,
                      const ReplayTimeBase& base, const ReplayOptions& options = {});
  // Streams `source` (at its first frame; `span` from a first pass) options.loops times: the
  // same frames at the same times as replay() of the whole log, loop after loop. Returns when the
  // last one is sent, or when the source ends early (a failure the caller reads from it).
  ReplayReport replay(FrameBlockSource& source, const LogSpan& span, const ReplayTimeBase& base,
                      const ReplayOptions& options = {});
  std::string_view interface_name() const { return socket_.interface_name(); }
  // Frames go to `transmitter` instead of the socket (tests without a bus); null: the socket.
  void use_transmitter(CanTransmitter* transmitter) { transmitter_ = transmitter; }

 private:
  class SocketTransmitter;
  CanTransmitter& transmitter();

  socketcan::CanSocket socket_;
  std::unique_ptr<SocketTransmitter> socket_transmitter_;
  CanTransmitter* transmitter_ = nullptr;
};

}  // namespace derail::hil
