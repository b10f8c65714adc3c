#pragma once
// Records the frames on a SocketCAN interface, with their kernel receive times (SO_TIMESTAMPNS
// through CanSocket), in its own thread: start() before a replay, stop() after it.
//
// By default only the monitor's outputs are kept: standard data frames 0x200..0x2FF
// (io/derail.dbc: DerailmentStatus 0x210 .. MonitorHealth 0x230), filtered in the kernel so a
// storm of input frames costs the recorder nothing. all_frames keeps every data, remote and
// error frame (every error class).
// Where the frames go:
//  - to a RecordedFrameSink, as they come, in the recorder's thread: a RecordWriter writes them as
//    a candump log in the input log's time base (rx - start_realtime + t_0, the base fixed before
//    the replay starts) to a temporary beside the output, a block of lines at a time, renamed
//    into place by commit() (files::AtomicFile: a failed run leaves no partial file; links,
//    directories and the run's inputs refused, devices and FIFOs written through). Memory: one
//    block, whatever the recording's length. `derail-hil replay --record` and run_live record so;
//  - without a sink, into memory, for frames() after stop(): short recordings (tests).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/files/atomic_file.hpp"
#include "derail/hil/replay_timing.hpp"
#include "derail/socketcan/can_socket.hpp"
#include "derail/vector_log/asc_writer.hpp"

namespace derail::hil {

inline constexpr std::uint32_t kMonitorOutputIdFirst = 0x200;
inline constexpr std::uint32_t kMonitorOutputIdLast = 0x2FF;

struct RecorderOptions {
  std::string iface = "vcan0";
  bool all_frames = false;
  int receive_buffer_bytes = 4 << 20;     // a 10 000 frames/s storm between two wake-ups
  std::size_t reserve_frames = 1U << 16;  // grows beyond, off any real-time path
};

struct RecorderCounts {
  std::uint64_t frames = 0;        // kept
  std::uint64_t error_frames = 0;  // of frames
  std::uint64_t queue_drops = 0;   // lost in the socket queue (SO_RXQ_OVFL)
  std::uint64_t receive_errors = 0;
};

// Where a recorder's frames go as they come (called in the recorder's thread, in receive order).
class RecordedFrameSink {
 public:
  virtual void take(std::span<const socketcan::RawFrame> frames) = 0;

 protected:
  ~RecordedFrameSink() = default;
};

// A recording written as it comes (see the top of this file).
class RecordWriter final : public RecordedFrameSink {
 public:
  static constexpr std::size_t kBlockFrames = 1024;  // lines formatted before each write (~50 KB)

  struct OpenResult;
  // `inputs`: the files the same run reads (never written onto).
  static OpenResult create(const std::string& path, const ReplayTimeBase& base, const candump::InterfaceName& log_iface,
                           const std::vector<std::string>& inputs = {});
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;
  ~RecordWriter();  // without commit(): the temporary is removed, the target left as it was

  // Converts, and writes a block once one is full. Frames before time 0 of the base are left out.
  void take(std::span<const socketcan::RawFrame> frames) override;
  // Writes the last lines, syncs and renames into place: "" or a message naming the file.
  std::string commit();

  std::uint64_t frames_written() const { return frames_; }  // lines, after commit()
  std::uint64_t left_out() const { return left_out_; }      // before time 0 of the base
  const std::string& path() const { return file_->path(); }

 private:
  RecordWriter(std::unique_ptr<files::AtomicFile> file, const ReplayTimeBase& base,
               const candump::InterfaceName& iface);
  void write_pending();

  std::unique_ptr<files::AtomicFile> file_;
  ReplayTimeBase base_;
  candump::InterfaceName iface_;
  std::string pending_;
  std::size_t pending_frames_ = 0;
  std::uint64_t frames_ = 0;
  std::uint64_t left_out_ = 0;
  std::string error_;                              // an invalid frame (never, for converted ones)
  std::unique_ptr<vector_log::CandumpToAsc> asc_;  // a path ending in .asc: the lines as Vector ASC
};

struct RecordWriter::OpenResult {
  std::unique_ptr<RecordWriter> writer;  // null on failure
  std::string error;                     // AtomicFile's: "<path>: <reason>" or "cannot create ..."
  bool ok() const { return writer != nullptr; }
};

// Its thread (a std::jthread: stopped and joined when the recorder goes, before the socket) holds
// `this`: neither copied nor moved.
class BusRecorder {
 public:
  BusRecorder() = default;
  BusRecorder(const BusRecorder&) = delete;
  BusRecorder& operator=(const BusRecorder&) = delete;

  // Opens the socket (frames are kept from here on) and starts the thread; frames go to `sink`
  // as they come (it must outlive stop()), or without one into memory for frames().
  socketcan::Error start(const RecorderOptions& options, RecordedFrameSink* sink = nullptr);
  // Stops the thread after draining what is queued; idempotent.
  void stop();
  bool running() const { return thread_.joinable(); }

  // After stop(), without a sink: the frames in the input log's time base, logged as log_iface.
  // Frames that would fall before time 0 of that base (received long before the replay of a
  // log that starts near 0) cannot be logged and are left out, counted in *left_out.
  std::vector<candump::LoggedFrame> frames(const ReplayTimeBase& base, const candump::InterfaceName& log_iface,
                                           std::uint64_t* left_out = nullptr) const;
  RecorderCounts counts() const;

 private:
  void run(const std::stop_token& stop);

  socketcan::CanSocket socket_;
  std::vector<socketcan::RawFrame> raw_;  // touched by the thread only until stop()
  RecordedFrameSink* sink_ = nullptr;
  std::uint64_t taken_ = 0;  // frames handed to the sink (thread, until stop())
  RecorderCounts counts_{};
  std::jthread thread_;  // last: stopped and joined first
};

// A received frame as a log line's frame (kind, id, flags, data), time converted.
candump::LoggedFrame to_logged_frame(const socketcan::RawFrame& frame, const ReplayTimeBase& base,
                                     const candump::InterfaceName& log_iface);

// The frames a recording keeps of `raw`, in order: converted, those before time 0 of the base
// left out and counted in *left_out (what frames() gives and what a RecordWriter writes).
std::vector<candump::LoggedFrame> recorded_frames(std::span<const socketcan::RawFrame> raw, const ReplayTimeBase& base,
                                                  const candump::InterfaceName& log_iface,
                                                  std::uint64_t* left_out = nullptr);

}  // namespace derail::hil
