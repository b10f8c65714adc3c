#include "derail/candump/frame_stream.hpp"

#include <string_view>

namespace derail::candump {

FrameStream::FrameStream(ByteSource& source, char* buffer, std::size_t capacity, const ReadOptions& options)
    : source_(&source), buffer_(buffer), capacity_(capacity), options_(options) {
  if (options_.max_gap_ns <= 0) options_.max_gap_ns = kDefaultMaxGap_ns;
}

LineError FrameStream::apply_clock_rule(std::int64_t& time_ns) {
  std::int64_t t = 0;
  if (__builtin_add_overflow(time_ns, offset_ns_, &t)) return LineError::timestamp_out_of_range;
  if (have_previous_ && t < previous_ns_) {
    if (!options_.accept_clock_steps) return LineError::time_goes_backwards;
    const std::int64_t step = previous_ns_ - t;  // > 0, and t >= 0 - offset: no overflow
    offset_ns_ += step;
    if (clock_.clock_steps++ == 0) clock_.first_step_line = line_number_;
    if (step > clock_.largest_step_ns) clock_.largest_step_ns = step;
    t = previous_ns_;
  } else if (have_previous_ && t - previous_ns_ > options_.max_gap_ns) {
    const std::int64_t gap = t - previous_ns_;
    offset_ns_ -= gap - options_.max_gap_ns;
    if (clock_.gaps_shortened++ == 0) clock_.first_gap_line = line_number_;
    if (gap > clock_.longest_gap_ns) clock_.longest_gap_ns = gap;
    t = previous_ns_ + options_.max_gap_ns;
  }
  have_previous_ = true;
  previous_ns_ = t;
  time_ns = t;
  return LineError::none;
}

bool is_blank_line(std::string_view line) {
  for (const char c : line)
    if (c != ' ' && c != '\t' && c != '\r') return false;
  return true;
}

bool FrameStream::read_line(bool& io_failed) {
  line_size_ = 0;
  cut_ = false;
  io_failed = false;
  bool got_any = false;
  for (;;) {
    if (pos_ == end_) {
      const std::ptrdiff_t n = source_->read(buffer_, capacity_);
      pos_ = 0;
      end_ = n > 0 ? static_cast<std::size_t>(n) : 0;
      if (n <= 0) {
        io_failed = n < 0;
        return got_any && !io_failed;  // a last line without '\n' still counts
      }
    }
    got_any = true;
    std::size_t i = pos_;
    while (i < end_ && buffer_[i] != '\n') ++i;
    const std::size_t chunk = i - pos_;
    const std::size_t room = kKeptLineLength - line_size_;
    if (chunk > room) cut_ = true;
    const std::size_t kept = chunk < room ? chunk : room;
    for (std::size_t k = 0; k < kept; ++k) line_[line_size_ + k] = buffer_[pos_ + k];
    line_size_ += kept;
    pos_ = i;
    if (i < end_) {
      ++pos_;  // the '\n'
      return true;
    }
  }
}

StreamStep FrameStream::next() {
  StreamStep step;
  for (;;) {
    bool io_failed = false;
    const bool have_line = read_line(io_failed);
    if (io_failed) {
      step.status = StreamStatus::io_error;
      step.line = line_number_;
      return step;
    }
    if (!have_line) {
      step.status = StreamStatus::end;
      return step;
    }
    ++line_number_;
    // A cut line is still classified by its start: a non-frame line of any length is one.
    const std::string_view line(line_, line_size_);
    LineParse parsed = parse_line(line);
    if (cut_ && parsed.kind != LineKind::ignored) {
      parsed.kind = LineKind::error;
      parsed.error = LineError::line_too_long;
    }
    switch (parsed.kind) {
      case LineKind::ignored:
        if (!is_blank_line(line)) {
          if (!options_.skip_non_frame_lines) {
            step.status = StreamStatus::line_error;
            step.line = line_number_;
            step.error = LineError::not_a_frame;
            return step;
          }
          ++skipped_;
        }
        ++ignored_;
        continue;
      case LineKind::frame:
        step.line = line_number_;
        step.frame = parsed.frame;
        if (const LineError e = apply_clock_rule(step.frame.time_ns); e != LineError::none) {
          step.status = StreamStatus::line_error;
          step.error = e;
          return step;
        }
        step.status = StreamStatus::frame;
        return step;
      case LineKind::error:
        step.status = StreamStatus::line_error;
        step.line = line_number_;
        step.error = parsed.error;
        return step;
    }
  }
}

}  // namespace derail::candump
