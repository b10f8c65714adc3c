#pragma once
// One line of a Vector ASC log at a time, as CANalyzer/CANoe and python-can's ASCWriter write
// it, for classic CAN:
//   date Tue Nov 14 10:13:20.000 pm 2023          the measurement's wall-clock date (local time)
//   base hex  timestamps absolute                 ids, lengths and data in hex or dec; times
//                                                 from the start, or each from the line before
//   internal events logged / no internal events logged, // comments
//   Begin Triggerblock Tue Nov 14 10:13:20.000 pm 2023    the start the times count from
//      0.000137 1  110             Rx   d 8 8C 00 30 75 00 00 01 00  [Length = ... BitCount = ...]
//      0.002000 1  1ABCDEx         Tx   r 8       remote (`r`, optional length), extended `x`
//      0.003000 1  ErrorFrame [...]              error frame (its details are not kept)
//   End TriggerBlock
// Other timestamped lines are events (`Start of measurement`, `1  Statistic: ...`, `CAN 1
// Status: ...`, `CANFD ...`, J1939): passed over and counted; CAN FD is not read. A line that is
// none of these, or a frame line that does not parse, is an error with its reason.
// Channel N is interface `can<N-1>` (python-can's numbering: candump's can0 is ASC channel 1).
// Times are kept exactly (decimal digits, never a double): the start's date plus the line's time.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "derail/candump/logged_frame.hpp"

namespace derail::vector_log {

enum class AscError : std::uint8_t {
  none,
  line_too_long,
  not_asc_line,
  bad_date,
  bad_base,
  bad_time,
  time_out_of_range,
  bad_channel,
  bad_id,
  id_out_of_range,
  bad_direction,
  bad_frame_type,
  bad_length,
  bad_data,
  data_missing,
};

std::string_view to_string(AscError error);

inline constexpr std::size_t kMaxAscLineLength = 4096;

enum class AscLineKind : std::uint8_t { frame, header, event, error };

struct AscLine {
  AscLineKind kind = AscLineKind::header;
  AscError error = AscError::none;  // kind == error
  candump::LoggedFrame frame;       // kind == frame
};

// Keeps what the header lines say (base, time format, start) for the lines after them.
class AscParser {
 public:
  // `line` without its '\n' (a trailing '\r' is allowed). Blank lines are `header` (no content).
  AscLine parse(std::string_view line);

 private:
  AscLine parse_timestamped(std::string_view line);
  AscLine parse_frame(std::int64_t time_ns, std::string_view channel, std::string_view rest) const;
  AscLine parse_text(std::string_view line);

  int base_ = 16;
  bool relative_ = false;          // each time counts from the timestamped line before it
  std::int64_t start_ns_ = 0;      // Begin Triggerblock's date, else the `date` line's
  bool have_block_start_ = false;  // a Triggerblock date overrides `date`
  std::int64_t previous_ns_ = 0;   // the last timestamped line's time, for relative files
};

}  // namespace derail::vector_log
