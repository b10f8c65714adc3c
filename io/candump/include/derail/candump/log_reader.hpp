#pragma once
// Reading candump logs on a host: LogReader streams a file of any size through a fixed buffer
// (the freestanding FrameStream of frame_stream.hpp, which splits and parses the lines for every
// reader); load_log() and parse_log() collect every frame and every error. Errors carry the
// 1-based line number: "line 12: data has odd number of hex digits". Never throws. A line that is
// not a frame is an error unless ReadOptions::skip_non_frame_lines (frame_stream.hpp).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "derail/candump/frame_stream.hpp"
#include "derail/candump/line_parser.hpp"
#include "derail/candump/log_file.hpp"
#include "derail/candump/logged_frame.hpp"

namespace derail::candump {

struct LineErrorAt {
  std::size_t line = 0;  // 1-based
  LineError error = LineError::none;
  std::string message() const;  // "line 12: <reason>"
  friend bool operator==(const LineErrorAt&, const LineErrorAt&) = default;
};

enum class ReadStatus : std::uint8_t {
  frame,       // `frame` holds the next frame
  line_error,  // `line_error` says which line and why; the next call goes on after it
  end,         // end of file
  io_error,    // the file could not be read; `io_message` says why
};

struct ReadStep {
  ReadStatus status = ReadStatus::end;
  LoggedFrame frame;
  LineErrorAt line_error;
  std::string io_message;
};

class LogReader {
 public:
  // Opens `path`; on failure `error` holds "cannot open <path>: <strerror>".
  struct OpenResult;
  static OpenResult open(const std::string& path, const ReadOptions& options = {});

  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;
  ~LogReader();

  // The next frame or malformed line; ignored lines (not starting with '(') are skipped.
  ReadStep next();

  std::size_t lines_read() const { return stream_->lines_read(); }
  std::size_t lines_ignored() const { return stream_->lines_ignored(); }
  std::size_t lines_skipped() const { return stream_->lines_skipped(); }
  const ClockAdjustments& clock_adjustments() const { return stream_->clock_adjustments(); }

 private:
  LogReader(std::unique_ptr<LogFile> file, const ReadOptions& options);

  // Behind pointers, so that a moved reader's stream still points at its source and buffer.
  std::unique_ptr<LogFile> file_;
  std::unique_ptr<char[]> buffer_;  // fread buffer
  std::unique_ptr<FrameStream> stream_;
};

struct LogReader::OpenResult {
  std::unique_ptr<LogReader> reader;  // null on failure
  std::string error;
  bool ok() const { return reader != nullptr; }
};

struct LoadedLog {
  std::vector<LoggedFrame> frames;
  std::vector<LineErrorAt> line_errors;  // every malformed line, in order
  std::string io_error;                  // set when the file could not be opened or read
  std::size_t lines = 0;
  std::size_t ignored_lines = 0;  // blank and skipped lines
  std::size_t skipped_lines = 0;  // non-frame lines skipped by ReadOptions::skip_non_frame_lines
  ClockAdjustments clock;         // what the clock rule did (frame_stream.hpp)
  bool ok() const { return line_errors.empty() && io_error.empty(); }
  // The io error, or the first line error, or empty.
  std::string first_error() const;
};

LoadedLog load_log(const std::string& path, const ReadOptions& options = {});
LoadedLog parse_log(std::string_view text, const ReadOptions& options = {});

}  // namespace derail::candump
