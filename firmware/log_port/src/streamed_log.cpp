#include "derail/log_port/streamed_log.hpp"

namespace derail::log_port {

LogScan scan_log(candump::ByteSource& source, char* buffer, std::size_t capacity, const candump::ReadOptions& options) {
  LogScan scan;
  candump::FrameStream stream(source, buffer, capacity, options);
  for (;;) {
    const candump::StreamStep step = stream.next();
    switch (step.status) {
      case candump::StreamStatus::frame:
        if (scan.frames++ == 0) {
          scan.first_ns = step.frame.time_ns;
          scan.iface = step.frame.iface;
        }
        scan.last_ns = step.frame.time_ns;
        continue;
      case candump::StreamStatus::line_error:
        // The first malformed line, as every program reports it.
        scan.status = LogScan::Status::line_error;
        scan.line = step.line;
        scan.error = step.error;
        break;
      case candump::StreamStatus::io_error:
        scan.status = LogScan::Status::read_error;
        scan.line = step.line;
        break;
      case candump::StreamStatus::end:
        if (scan.frames == 0) scan.status = LogScan::Status::no_frames;
        break;
    }
    scan.skipped_lines = stream.lines_skipped();
    scan.clock = stream.clock_adjustments();
    return scan;
  }
}

const candump::LoggedFrame* StreamedLogSource::peek() {
  if (have_next_) return &next_;
  if (ended_) return nullptr;
  const candump::StreamStep step = stream_.next();
  if (step.status == candump::StreamStatus::frame) {
    next_ = step.frame;
    have_next_ = true;
    return &next_;
  }
  ended_ = true;
  failed_ = step.status != candump::StreamStatus::end;
  return nullptr;
}

}  // namespace derail::log_port
