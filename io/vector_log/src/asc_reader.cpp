#include "derail/vector_log/asc_reader.hpp"

#include <cerrno>
#include <cstring>

namespace derail::vector_log {
namespace {

constexpr std::size_t kReadBufferSize = std::size_t{64} * 1024;

}  // namespace

AscReader::AscReader(std::unique_ptr<candump::LogFile> file)
    : file_(std::move(file)), buffer_(new char[kReadBufferSize]) {
  line_.reserve(kMaxAscLineLength + 1);
}

AscReader::OpenResult AscReader::open(const std::string& path) {
  OpenResult r;
  candump::LogFile::OpenResult opened = candump::LogFile::open(path);
  if (!opened.ok()) {
    r.error = std::move(opened.error);
    return r;
  }
  r.reader.reset(new AscReader(std::move(opened.file)));
  return r;
}

bool AscReader::read_line(bool& io_failed) {
  line_.clear();
  bool any = false;
  for (;;) {
    if (pos_ == end_) {
      const std::ptrdiff_t n = file_->read(buffer_.get(), kReadBufferSize);
      if (n < 0) {
        io_failed = true;
        return false;
      }
      if (n == 0) return any;  // a last line without '\n' counts
      pos_ = 0;
      end_ = static_cast<std::size_t>(n);
    }
    any = true;
    const char* start = buffer_.get() + pos_;
    const void* nl = std::memchr(start, '\n', end_ - pos_);
    const std::size_t take =
        nl != nullptr ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : end_ - pos_;
    // Kept up to one character past the limit, so that the parser sees the line as too long.
    const std::size_t room = kMaxAscLineLength + 1 - line_.size();
    line_.append(start, take < room ? take : room);
    pos_ += take;
    if (nl != nullptr) {
      ++pos_;
      return true;
    }
  }
}

FrameStep AscReader::next() {
  FrameStep step;
  if (failed_) return step;
  for (;;) {
    bool io_failed = false;
    if (!read_line(io_failed)) {
      if (io_failed) {
        failed_ = true;
        step.status = FrameStep::Status::error;
        step.error = "read error after line " + std::to_string(line_number_) + ": " + std::strerror(errno);
      }
      return step;
    }
    ++line_number_;
    const AscLine parsed = parser_.parse(line_);
    switch (parsed.kind) {
      case AscLineKind::header: continue;
      case AscLineKind::event: ++events_; continue;
      case AscLineKind::frame:
        step.status = FrameStep::Status::frame;
        step.frame = parsed.frame;
        return step;
      case AscLineKind::error:
        failed_ = true;
        step.status = FrameStep::Status::error;
        step.error = "line " + std::to_string(line_number_) + ": " + std::string(to_string(parsed.error));
        return step;
    }
  }
}

bool AscReader::rewind() {
  pos_ = end_ = 0;
  failed_ = false;
  parser_ = AscParser();
  line_number_ = 0;
  events_ = 0;
  return file_->rewind();
}

}  // namespace derail::vector_log
