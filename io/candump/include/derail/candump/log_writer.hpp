#pragma once
// Writing candump logs in the `candump -l` format (line_format.hpp).
//
// write_log_atomically(): a whole log, written to a temporary file in the same directory,
// fsync'ed and renamed over `path`, so readers see the old file or the complete new one, never a
// half-written log.
// StreamingLogWriter: long recordings. Lines are buffered and handed to the kernel in whole
// lines every `flush_every_frames` frames (1 = every frame), on flush() and on close(); sync()
// additionally fsyncs. A crash loses at most the unflushed frames, never part of a line.
// It writes in place (truncating or appending: not atomic; a result written whole or not at all
// goes through files::AtomicFile), onto what files::classify_output_target allows: a new or
// regular file (never through a symbolic link: O_NOFOLLOW), a character device or a FIFO written
// through; a link to a file, a directory, a socket or a block device is refused with the reason.
// Neither throws; errors come back as strings ("frame 12: negative timestamp").
#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "derail/candump/line_format.hpp"
#include "derail/candump/logged_frame.hpp"

namespace derail::candump {

struct WriteOptions {
  TimestampPrecision precision = TimestampPrecision::microseconds;
};

struct WriteResult {
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// Checks every frame first: an invalid frame leaves `path` untouched.
WriteResult write_log_atomically(const std::string& path, std::span<const LoggedFrame> frames,
                                 const WriteOptions& options = {});

// The whole log as text (what write_log_atomically writes); error set on an invalid frame.
struct FormattedLog {
  std::string text;
  std::string error;
  bool ok() const { return error.empty(); }
};
FormattedLog format_log(std::span<const LoggedFrame> frames, const WriteOptions& options = {});

struct StreamingWriteOptions {
  TimestampPrecision precision = TimestampPrecision::microseconds;
  std::size_t flush_every_frames = 1;  // 0 is taken as 1
  bool append = false;                 // append to an existing log instead of truncating it
};

class StreamingLogWriter {
 public:
  struct OpenResult;
  static OpenResult open(const std::string& path, const StreamingWriteOptions& options = {});

  StreamingLogWriter(const StreamingLogWriter&) = delete;
  StreamingLogWriter& operator=(const StreamingLogWriter&) = delete;
  ~StreamingLogWriter();  // flushes and closes; errors are lost, call close() to see them

  // Adds a frame. An invalid frame is not written and returns its error; an I/O error is
  // sticky (every later call returns it).
  WriteResult write(const LoggedFrame& frame);
  WriteResult flush();
  WriteResult sync();  // flush + fsync
  WriteResult close();

  std::size_t frames_written() const { return frames_; }

 private:
  StreamingLogWriter(int fd, const StreamingWriteOptions& options);
  WriteResult write_out();

  int fd_ = -1;
  StreamingWriteOptions options_;
  std::string pending_;
  std::size_t pending_frames_ = 0;
  std::size_t frames_ = 0;
  std::string sticky_error_;
};

struct StreamingLogWriter::OpenResult {
  std::unique_ptr<StreamingLogWriter> writer;  // null on failure
  std::string error;
  bool ok() const { return writer != nullptr; }
};

}  // namespace derail::candump
