#include "derail/candump/log_reader.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "derail/candump/log_file.hpp"
#include "derail/files/file_checks.hpp"

namespace derail::candump {
namespace {

constexpr std::size_t kReadBufferSize = std::size_t{64} * 1024;

}  // namespace

LogFile::~LogFile() {
  if (file_ != nullptr) (void)std::fclose(file_);  // read only: nothing is lost if it fails
}

LogFile::OpenResult LogFile::open(const std::string& path) {
  OpenResult r;
  // Non-blocking open, so that a FIFO is refused by the check instead of blocking here; what was
  // opened is what is checked (io/files: regular, of a plausible size, nobody else may change it).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    r.error = "cannot open " + path + ": " + std::strerror(errno);
    return r;
  }
  if (const files::FileCheck check = files::check_open_file(fd, path, files::FileKind::candump_log); !check.ok) {
    ::close(fd);
    r.error = "refused " + check.error;
    return r;
  }
  (void)::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "rb");
  if (f == nullptr) {
    r.error = "cannot open " + path + ": " + std::strerror(errno);
    ::close(fd);
    return r;
  }
  r.file.reset(new LogFile(f, path));
  return r;
}

std::ptrdiff_t LogFile::read(char* out, std::size_t capacity) {
  const std::size_t n = std::fread(out, 1, capacity, file_);
  if (n == 0 && std::ferror(file_) != 0) return -1;
  return static_cast<std::ptrdiff_t>(n);
}

bool LogFile::rewind() {
  std::clearerr(file_);
  return std::fseek(file_, 0, SEEK_SET) == 0;
}

std::string LineErrorAt::message() const {
  std::string m = "line " + std::to_string(line) + ": ";
  m += to_string(error);
  return m;
}

std::string LoadedLog::first_error() const {
  if (!io_error.empty()) return io_error;
  if (!line_errors.empty()) return line_errors.front().message();
  return {};
}

LogReader::LogReader(std::unique_ptr<LogFile> file, const ReadOptions& options)
    : file_(std::move(file)),
      buffer_(new char[kReadBufferSize]),
      stream_(std::make_unique<FrameStream>(*file_, buffer_.get(), kReadBufferSize, options)) {}

LogReader::LogReader(LogReader&&) noexcept = default;
LogReader& LogReader::operator=(LogReader&&) noexcept = default;
LogReader::~LogReader() = default;

LogReader::OpenResult LogReader::open(const std::string& path, const ReadOptions& options) {
  OpenResult r;
  LogFile::OpenResult opened = LogFile::open(path);
  if (!opened.ok()) {
    r.error = std::move(opened.error);
    return r;
  }
  r.reader.reset(new LogReader(std::move(opened.file), options));
  return r;
}

ReadStep LogReader::next() {
  ReadStep step;
  const StreamStep s = stream_->next();
  switch (s.status) {
    case StreamStatus::frame:
      step.status = ReadStatus::frame;
      step.frame = s.frame;
      break;
    case StreamStatus::line_error:
      step.status = ReadStatus::line_error;
      step.line_error = {s.line, s.error};
      break;
    case StreamStatus::end: step.status = ReadStatus::end; break;
    case StreamStatus::io_error:
      step.status = ReadStatus::io_error;
      step.io_message = "read error after line " + std::to_string(s.line) + ": " + std::strerror(errno);
      break;
  }
  return step;
}

namespace {

// What a whole read counted, from the reader or the stream it read through.
template <class Counted>
void take_counts(const Counted& c, LoadedLog& log) {
  log.lines = c.lines_read();
  log.ignored_lines = c.lines_ignored();
  log.skipped_lines = c.lines_skipped();
  log.clock = c.clock_adjustments();
}

}  // namespace

LoadedLog load_log(const std::string& path, const ReadOptions& options) {
  LoadedLog log;
  LogReader::OpenResult opened = LogReader::open(path, options);
  if (!opened.ok()) {
    log.io_error = opened.error;
    return log;
  }
  LogReader& reader = *opened.reader;
  for (;;) {
    ReadStep step = reader.next();
    if (step.status == ReadStatus::frame) {
      log.frames.push_back(step.frame);
    } else if (step.status == ReadStatus::line_error) {
      log.line_errors.push_back(step.line_error);
    } else {
      if (step.status == ReadStatus::io_error) log.io_error = step.io_message;
      break;
    }
  }
  take_counts(reader, log);
  return log;
}

namespace {

// A text in memory as the stream's ByteSource.
class TextSource final : public ByteSource {
 public:
  explicit TextSource(std::string_view text) : text_(text) {}
  std::ptrdiff_t read(char* out, std::size_t capacity) override {
    const std::size_t n = std::min(capacity, text_.size());
    std::memcpy(out, text_.data(), n);
    text_.remove_prefix(n);
    return static_cast<std::ptrdiff_t>(n);
  }

 private:
  std::string_view text_;
};

}  // namespace

LoadedLog parse_log(std::string_view text, const ReadOptions& options) {
  LoadedLog log;
  TextSource source(text);
  std::vector<char> buffer(std::min(kReadBufferSize, text.size() + 1));
  FrameStream stream(source, buffer.data(), buffer.size(), options);
  for (;;) {
    const StreamStep step = stream.next();
    if (step.status == StreamStatus::frame) {
      log.frames.push_back(step.frame);
    } else if (step.status == StreamStatus::line_error) {
      log.line_errors.push_back({step.line, step.error});
    } else {
      break;
    }
  }
  take_counts(stream, log);
  return log;
}

}  // namespace derail::candump
