#include "derail/candump/log_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "derail/files/atomic_file.hpp"
#include "derail/files/output_target.hpp"
#include "derail/files/write_all.hpp"

namespace derail::candump {
namespace {

std::string errno_message(const std::string& what) { return what + ": " + std::strerror(errno); }

std::string frame_error(std::size_t index, FrameError error) {
  return "frame " + std::to_string(index + 1) + ": " + std::string(to_string(error));
}

}  // namespace

FormattedLog format_log(std::span<const LoggedFrame> frames, const WriteOptions& options) {
  FormattedLog log;
  log.text.reserve(frames.size() * 48);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameError e = append_line(frames[i], options.precision, log.text);
    if (e != FrameError::none) {
      log.text.clear();
      log.error = frame_error(i, e);
      return log;
    }
  }
  return log;
}

WriteResult write_log_atomically(const std::string& path, std::span<const LoggedFrame> frames,
                                 const WriteOptions& options) {
  const FormattedLog log = format_log(frames, options);
  if (!log.ok()) return {log.error};
  if (std::string e = files::write_file_atomically(path, log.text); !e.empty()) return {std::move(e)};
  return {};
}

StreamingLogWriter::StreamingLogWriter(int fd, const StreamingWriteOptions& options) : fd_(fd), options_(options) {
  if (options_.flush_every_frames == 0) options_.flush_every_frames = 1;
  pending_.reserve(options_.flush_every_frames * kMaxFormattedLineLength);
}

StreamingLogWriter::OpenResult StreamingLogWriter::open(const std::string& path, const StreamingWriteOptions& options) {
  OpenResult r;
  // The output rules of every writer (files/output_target.hpp): a link, a directory, a socket or a
  // block device is refused; a character device or a FIFO is written through, never truncated.
  const files::OutputTarget target = files::classify_output_target(path);
  if (target.kind == files::OutputTarget::Kind::refused) {
    r.error = target.error;
    return r;
  }
  const int flags = target.kind == files::OutputTarget::Kind::stream
                        ? O_WRONLY | O_NOCTTY | O_CLOEXEC
                        : O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC | (options.append ? O_APPEND : O_TRUNC);
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) {
    r.error = errno_message("cannot open " + path);
    return r;
  }
  r.writer.reset(new StreamingLogWriter(fd, options));
  return r;
}

StreamingLogWriter::~StreamingLogWriter() { close(); }

WriteResult StreamingLogWriter::write(const LoggedFrame& frame) {
  if (!sticky_error_.empty()) return {sticky_error_};
  if (fd_ < 0) return {"write after close"};
  const FrameError e = append_line(frame, options_.precision, pending_);
  if (e != FrameError::none) return {frame_error(frames_, e)};
  ++frames_;
  if (++pending_frames_ >= options_.flush_every_frames) return write_out();
  return {};
}

WriteResult StreamingLogWriter::write_out() {
  if (!sticky_error_.empty()) return {sticky_error_};
  if (fd_ < 0) return {};
  if (!files::write_all(fd_, pending_.data(), pending_.size())) {
    sticky_error_ = errno_message("cannot write log");
    return {sticky_error_};
  }
  pending_.clear();
  pending_frames_ = 0;
  return {};
}

WriteResult StreamingLogWriter::flush() { return write_out(); }

WriteResult StreamingLogWriter::sync() {
  WriteResult r = write_out();
  if (!r.ok() || fd_ < 0) return r;
  if (::fsync(fd_) != 0) {
    sticky_error_ = errno_message("cannot sync log");
    return {sticky_error_};
  }
  return {};
}

WriteResult StreamingLogWriter::close() {
  if (fd_ < 0) return {sticky_error_};
  WriteResult r = write_out();
  if (::close(fd_) != 0 && r.ok()) r.error = errno_message("cannot close log");
  fd_ = -1;
  return r;
}

}  // namespace derail::candump
