#pragma once
// Writing Vector ASC logs of classic CAN frames, as python-can's ASCWriter and CANalyzer write
// them and both read them back:
//   date Tue Nov 14 10:13:20.000 pm 2023
//   base hex  timestamps absolute
//   internal events logged
//   Begin Triggerblock Tue Nov 14 10:13:20.000 pm 2023
//      0.000000 Start of measurement
//      0.000137 1  110             Rx   d 8 8C 00 30 75 00 00 01 00
//   End TriggerBlock
// The measurement starts at the whole second of the first frame (local time, as the format has
// it), so each line's time, relative to it, keeps the frame's microseconds exactly (truncated
// from nanoseconds, as candump -l does). Interface `canN` (any name ending in digits N) is
// channel N+1, other names channel 1. Error frames are written as `ErrorFrame` (their class bits
// are not kept); CAN FD frames are refused.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "derail/candump/logged_frame.hpp"

namespace derail::vector_log {

inline constexpr std::string_view kAscFooter = "End TriggerBlock\n";

// The header of a measurement whose first frame is stamped first_frame_ns.
std::string asc_header(std::int64_t first_frame_ns);
// The start the lines count from: first_frame_ns at its whole second.
std::int64_t asc_start_ns(std::int64_t first_frame_ns);

// Appends the frame's line to `out`; "" on success, else why it cannot be written (nothing
// appended): before the start, CAN FD, or a frame candump's check refuses.
std::string append_asc_line(const candump::LoggedFrame& frame, std::int64_t start_ns, std::string& out);

// A whole log, written to a temporary, synced and renamed over `path` (files::AtomicFile): every
// frame is checked first, so an invalid frame leaves `path` as it was. "" or the error.
std::string write_asc_atomically(const std::string& path, std::span<const candump::LoggedFrame> frames,
                                 const std::vector<std::string>& inputs = {});

// candump text (whole `(...) iface id#data` lines, in any pieces) turned into ASC text as it
// comes, for a writer that produces candump lines (derail replay's output, derail-hil's
// recording): each piece's ASC text goes to `put`. The header is written with the first frame.
class CandumpToAsc {
 public:
  using Put = bool (*)(void* context, std::string_view text);
  CandumpToAsc(Put put, void* context) : put_(put), context_(context) {}
  // False when a line could not be parsed or written as ASC, or `put` failed (sticky).
  bool write(std::string_view candump_text);
  // The footer (and a header, if no frame came); false on any failure before or now.
  bool finish();
  const std::string& error() const { return error_; }

 private:
  bool emit(std::string_view candump_line);

  Put put_;
  void* context_;
  std::string partial_;  // a line not yet ended by '\n'
  std::string text_;
  bool started_ = false;
  std::int64_t start_ns_ = 0;
  std::string error_;
};

}  // namespace derail::vector_log
