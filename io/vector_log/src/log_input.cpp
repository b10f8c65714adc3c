#include "derail/vector_log/log_input.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "derail/candump/line_format.hpp"
#include "derail/candump/log_file.hpp"
#include "derail/vector_log/asc_reader.hpp"
#include "derail/vector_log/blf_reader.hpp"

namespace derail::vector_log {
namespace {

bool ends_with_nocase(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const char c = s[s.size() - suffix.size() + i];
    if (std::tolower(static_cast<unsigned char>(c)) != suffix[i]) return false;
  }
  return true;
}

class CandumpInput final : public LogInput {
 public:
  explicit CandumpInput(std::unique_ptr<candump::LogFile> file) : file_(std::move(file)) {}
  std::ptrdiff_t read(char* out, std::size_t capacity) override { return file_->read(out, capacity); }
  bool rewind() override { return file_->rewind(); }
  const std::string& error() const override { return none_; }
  LogFormat format() const override { return LogFormat::candump; }

 private:
  std::unique_ptr<candump::LogFile> file_;
  std::string none_;
};

// A reader's frames as candump lines (nanosecond times: nothing is lost), one line at a time.
class TextInput : public LogInput {
 public:
  std::ptrdiff_t read(char* out, std::size_t capacity) override {
    while (at_ == pending_.size()) {
      if (failed_) return -1;
      pending_.clear();
      at_ = 0;
      const FrameStep step = next_frame();
      if (step.status == FrameStep::Status::end) return 0;
      if (step.status == FrameStep::Status::error) {
        error_ = step.error;
        failed_ = true;
        return -1;
      }
      const std::size_t lines = lines_so_far();
      // Blank lines for the lines passed over, so that the stream's line numbers are the file's.
      pending_.append(lines - lines_emitted_ - 1, '\n');
      lines_emitted_ = lines;
      if (const candump::FrameError e =
              candump::append_line(step.frame, candump::TimestampPrecision::nanoseconds, pending_);
          e != candump::FrameError::none) {
        error_ = where() + std::string(candump::to_string(e));
        failed_ = true;
        return -1;
      }
    }
    const std::size_t n = std::min(capacity, pending_.size() - at_);
    std::memcpy(out, pending_.data() + at_, n);
    at_ += n;
    return static_cast<std::ptrdiff_t>(n);
  }
  bool rewind() override {
    pending_.clear();
    at_ = lines_emitted_ = 0;
    failed_ = false;
    error_.clear();
    return rewind_reader();
  }
  const std::string& error() const override { return error_; }

 protected:
  virtual FrameStep next_frame() = 0;
  virtual std::size_t lines_so_far() = 0;  // the file's lines taken, up to the last frame's
  virtual std::string where() = 0;         // the last frame's place, for a frame candump refuses
  virtual bool rewind_reader() = 0;

 private:
  std::string pending_;
  std::size_t at_ = 0;
  std::size_t lines_emitted_ = 0;
  bool failed_ = false;
  std::string error_;
};

class AscInput final : public TextInput {
 public:
  explicit AscInput(std::unique_ptr<AscReader> reader) : reader_(std::move(reader)) {}
  LogFormat format() const override { return LogFormat::asc; }

 private:
  FrameStep next_frame() override { return reader_->next(); }
  std::size_t lines_so_far() override { return reader_->lines_read(); }
  std::string where() override { return "line " + std::to_string(reader_->lines_read()) + ": "; }
  bool rewind_reader() override { return reader_->rewind(); }
  std::unique_ptr<AscReader> reader_;
};

class BlfInput final : public TextInput {
 public:
  explicit BlfInput(std::unique_ptr<BlfReader> reader) : reader_(std::move(reader)) {}
  LogFormat format() const override { return LogFormat::blf; }

 private:
  FrameStep next_frame() override {
    ++frames_;
    return reader_->next();
  }
  std::size_t lines_so_far() override { return frames_; }
  std::string where() override { return "frame " + std::to_string(frames_) + ": "; }
  bool rewind_reader() override {
    frames_ = 0;
    return reader_->rewind();
  }
  std::unique_ptr<BlfReader> reader_;
  std::size_t frames_ = 0;
};

}  // namespace

LogFormat log_format_of(std::string_view path) {
  if (ends_with_nocase(path, ".asc")) return LogFormat::asc;
  if (ends_with_nocase(path, ".blf")) return LogFormat::blf;
  return LogFormat::candump;
}

std::string_view to_string(LogFormat format) {
  switch (format) {
    case LogFormat::candump: return "candump";
    case LogFormat::asc: return "ASC";
    case LogFormat::blf: return "BLF";
  }
  return "candump";
}

OpenedLog open_log(const std::string& path) {
  OpenedLog r;
  switch (log_format_of(path)) {
    case LogFormat::asc: {
      AscReader::OpenResult opened = AscReader::open(path);
      if (opened.ok()) r.log = std::make_unique<AscInput>(std::move(opened.reader));
      r.error = std::move(opened.error);
      return r;
    }
    case LogFormat::blf: {
      BlfReader::OpenResult opened = BlfReader::open(path);
      if (opened.ok()) r.log = std::make_unique<BlfInput>(std::move(opened.reader));
      r.error = std::move(opened.error);
      return r;
    }
    case LogFormat::candump: break;
  }
  candump::LogFile::OpenResult opened = candump::LogFile::open(path);
  if (opened.ok()) r.log = std::make_unique<CandumpInput>(std::move(opened.file));
  r.error = std::move(opened.error);
  return r;
}

}  // namespace derail::vector_log
