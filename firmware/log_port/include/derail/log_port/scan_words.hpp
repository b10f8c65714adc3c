#pragma once
// A log scan's result and the clock rule's adjustments in words, the same in every host program
// that replays a log (`derail replay`, `derail-hil replay`): "line 2: timestamp earlier than ...".
// Host only (std::string); header-only, so the freestanding library stays free of it.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "derail/candump/frame_stream.hpp"
#include "derail/log_port/streamed_log.hpp"

namespace derail::log_port {

// Why a scan failed ("" when it did not); a read error with errno's reason as it stands.
inline std::string scan_error_words(const LogScan& scan) {
  switch (scan.status) {
    case LogScan::Status::ok: return "";
    case LogScan::Status::line_error:
      return "line " + std::to_string(scan.line) + ": " + std::string(candump::to_string(scan.error));
    case LogScan::Status::read_error:
      return "read error after line " + std::to_string(scan.line) + ": " + std::strerror(errno);
    case LogScan::Status::no_frames: return "no frames";
  }
  return "";
}

// What the clock rule did ("" when nothing): counts, the first line, the largest step or gap.
inline std::string clock_adjustment_words(const candump::ClockAdjustments& c, std::int64_t max_gap_ns) {
  std::string words;
  char text[200];
  if (c.clock_steps != 0) {
    // At worst cut at 200 characters: the return value is not needed.
    (void)std::snprintf(
        text, sizeof text, "%zu clock step%s back taken as such (first at line %zu, the largest %.6f s)", c.clock_steps,
        c.clock_steps == 1 ? "" : "s", c.first_step_line, static_cast<double>(c.largest_step_ns) * 1e-9);
    words += text;
  }
  if (c.gaps_shortened != 0) {
    (void)std::snprintf(
        text, sizeof text, "%s%zu gap%s longer than %g s shortened to it (first before line %zu, the longest %.3f s)",
        words.empty() ? "" : "; ", c.gaps_shortened, c.gaps_shortened == 1 ? "" : "s",
        static_cast<double>(max_gap_ns) * 1e-9, c.first_gap_line, static_cast<double>(c.longest_gap_ns) * 1e-9);
    words += text;
  }
  return words;
}

}  // namespace derail::log_port
