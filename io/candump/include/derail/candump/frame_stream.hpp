#pragma once
// A candump log as a stream of frames, read in chunks through a caller's buffer from any source of
// bytes: a file through stdio on a host (LogReader), a file through semihosting on a
// microcontroller. Lines are split and parsed here, once for every reader: a line longer than
// kMaxLineLength is kept cut and reported as too long (unless it is ignored: comments of any length
// are), lines not starting with '(' are counted and skipped, a last line without '\n' counts.
// The log's clock follows one rule here, for every reader (ReadOptions): a frame stamped earlier
// than the frame before it is an error, or a clock step when accepted; a gap between two frames
// longer than a limit is shortened to the limit. Either way the times of the frames after it move
// by the same amount, so the stream's times never go backwards and never jump further than the
// limit: a replay's work is bounded by its frames, not by its timestamps.
// Freestanding: no heap, no exceptions, no OS call; the stream never holds more than one line.
#include <cstddef>
#include <cstdint>

#include "derail/candump/line_parser.hpp"
#include "derail/candump/logged_frame.hpp"

namespace derail::candump {

// Where a stream's bytes come from. Protected, non-virtual destructor: a stream never owns it.
class ByteSource {
 public:
  // Up to `capacity` bytes into `out`: the number read, 0 at the end, negative on a read error.
  virtual std::ptrdiff_t read(char* out, std::size_t capacity) = 0;

 protected:
  ~ByteSource() = default;
};

// The longest silence a replay lives through as it was logged (an hour: a day's recording with the
// logger paused overnight replays in minutes, not hours of ticks with every input lost).
inline constexpr std::int64_t kDefaultMaxGap_ns = 3600LL * 1'000'000'000LL;

struct ReadOptions {
  // A line that is not a frame: counted and skipped instead of an error (not_a_frame).
  bool skip_non_frame_lines = false;
  // A frame stamped earlier than the one before it (two interfaces merged, a clock stepped back)
  // is the error time_goes_backwards, or with this a clock step: that frame and every later one
  // are moved later by the step, so the frame keeps the time of the one before it.
  bool accept_clock_steps = false;
  // A gap between two frames longer than this (> 0) is shortened to it: that frame and every later
  // one are moved earlier by the excess. The monitor has long lost every input by then.
  std::int64_t max_gap_ns = kDefaultMaxGap_ns;
};

// What the stream did to the log's clock (ReadOptions): counted, with the first line of each.
struct ClockAdjustments {
  std::size_t clock_steps = 0;       // backward steps taken (accept_clock_steps)
  std::size_t first_step_line = 0;   // 1-based, 0 when none
  std::int64_t largest_step_ns = 0;  // how far back the largest went
  std::size_t gaps_shortened = 0;    // gaps longer than max_gap_ns
  std::size_t first_gap_line = 0;    // 1-based line of the frame after the first such gap, 0 when none
  std::int64_t longest_gap_ns = 0;   // as logged, before shortening
  bool any() const { return clock_steps != 0 || gaps_shortened != 0; }
};

enum class StreamStatus : std::uint8_t {
  frame,       // `frame` holds the next frame
  line_error,  // `line` and `error` say which line and why; the next call goes on after it
  end,         // end of the bytes
  io_error,    // the source failed (after `line` lines)
};

struct StreamStep {
  StreamStatus status = StreamStatus::end;
  LoggedFrame frame;
  std::size_t line = 0;  // 1-based number of the line of a frame or an error
  LineError error = LineError::none;
};

class FrameStream {
 public:
  // `buffer` (capacity bytes, at least 1) is the read buffer; it and the source must outlive the
  // stream. A line that is not a frame (it does not start with '(': a stray text line, a comment)
  // is an error, `not_a_frame`, unless skip_non_frame_lines: then it is skipped and counted. Blank
  // lines (only blanks, tabs or a '\r') are no content and are always passed over. Frames come
  // with their times after the clock rule (ReadOptions).
  FrameStream(ByteSource& source, char* buffer, std::size_t capacity, const ReadOptions& options = {});

  // The next frame or malformed line.
  StreamStep next();

  std::size_t lines_read() const { return line_number_; }
  // Lines passed over: blank lines, and the non-frame lines skipped by the option.
  std::size_t lines_ignored() const { return ignored_; }
  // Non-frame lines skipped (skip_non_frame_lines).
  std::size_t lines_skipped() const { return skipped_; }
  const ClockAdjustments& clock_adjustments() const { return clock_; }

 private:
  // Lines kept beyond this are cut: parse_line rejects them as too long (or ignores a comment).
  static constexpr std::size_t kKeptLineLength = kMaxLineLength + 1;
  // Reads one line into line_; false at the end (or on a read error, io_failed set).
  bool read_line(bool& io_failed);
  // The clock rule for a parsed frame's time: none when the frame is taken (its time adjusted),
  // else why the line is an error.
  LineError apply_clock_rule(std::int64_t& time_ns);

  ByteSource* source_;
  char* buffer_;
  std::size_t capacity_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  char line_[kKeptLineLength] = {};
  std::size_t line_size_ = 0;
  bool cut_ = false;
  std::size_t line_number_ = 0;
  std::size_t ignored_ = 0;
  std::size_t skipped_ = 0;
  ReadOptions options_;
  bool have_previous_ = false;
  std::int64_t previous_ns_ = 0;  // the last frame's time, adjusted
  std::int64_t offset_ns_ = 0;    // added to every logged time from here on
  ClockAdjustments clock_;
};

// True for a line with nothing but blanks, tabs and a '\r'.
bool is_blank_line(std::string_view line);

}  // namespace derail::candump
