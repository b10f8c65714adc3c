#pragma once
// A candump log replayed as it is read, the same on every port (`derail replay` and `derail-hil`
// on Linux through stdio, the Cortex-M7 image through semihosting): a first pass (scan_log) finds
// the log's span, its interface and its first bad line before the monitor starts; the run reads
// it again as a LogFrameSource (StreamedLogSource). Nothing is held but one frame and the
// caller's read buffer, so a day's recording replays in the memory of a few seconds of it. Both
// passes read through the same candump::FrameStream with the same ReadOptions, so they see the
// same frames at the same (clock-rule adjusted) times.
// Freestanding: no heap, no exceptions, no OS call.
#include <cstddef>
#include <cstdint>

#include "derail/candump/frame_stream.hpp"
#include "derail/candump/logged_frame.hpp"
#include "derail/log_port/log_port.hpp"

namespace derail::log_port {

// What the first pass found: the log must be readable and well-formed, with at least one frame.
struct LogScan {
  enum class Status : std::uint8_t { ok, read_error, line_error, no_frames } status = Status::ok;
  std::size_t frames = 0;
  std::size_t line = 0;  // of the line error (or the lines read before a read error)
  candump::LineError error = candump::LineError::none;
  std::int64_t first_ns = 0;      // the first frame's time (the first tick's), in log order
  std::int64_t last_ns = 0;       // the last frame's (the run ends at the first tick after it)
  candump::InterfaceName iface;   // the first frame's interface: the output log's
  std::size_t skipped_lines = 0;  // non-frame lines skipped (ReadOptions::skip_non_frame_lines)
  candump::ClockAdjustments clock;
  bool ok() const { return status == Status::ok; }
};

// Reads `source` to its end (or its first bad line) through `buffer`.
LogScan scan_log(candump::ByteSource& source, char* buffer, std::size_t capacity, const candump::ReadOptions& options);

// The log read again, frame by frame, as the monitor's frame source.
class StreamedLogSource final : public LogFrameSource {
 public:
  // `source` is at the log's start; `buffer` is the stream's read buffer; both outlive this.
  StreamedLogSource(candump::ByteSource& source, char* buffer, std::size_t capacity,
                    const candump::ReadOptions& options)
      : stream_(source, buffer, capacity, options) {}
  // The stream met a line error or a read error (the log changed since it was scanned).
  bool failed() const { return failed_; }
  // Frames taken from the log so far (every kind).
  std::uint64_t frames_read() const { return frames_read_; }

 private:
  const candump::LoggedFrame* peek() override;
  void pop() override {
    have_next_ = false;
    ++frames_read_;
  }

  candump::FrameStream stream_;
  candump::LoggedFrame next_;
  bool have_next_ = false;
  bool ended_ = false;
  bool failed_ = false;
  std::uint64_t frames_read_ = 0;
};

}  // namespace derail::log_port
