#pragma once
// Parses one line of a candump log: `(1579857014.345944) can0 123#DEADBEEF`.
//
// Accepted, as `candump -l`, `candump -L`, canplayer and python-can write or read it:
//   timestamp   `(` seconds `.` 6 or 9 fraction digits `)`, kept exactly as nanoseconds
//   interface   1..15 characters; fields separated by one or more spaces or tabs
//   frame       3 hex digits (standard id, <= 0x7FF) or 8 (extended, <= 0x1FFFFFFF, or an
//               error frame when CAN_ERR_FLAG 0x20000000 is set), then `#` and
//                 data     0..8 bytes as hex pairs, optionally separated by `.` (canplayer),
//                          8 bytes may be followed by `_` and a raw DLC 9..F
//                 remote   `R` or `r`, optionally the requested length 0..8 (8 may have `_` DLC)
//                 CAN FD   `#`, a flags nibble, 0..64 bytes
//   direction   optional trailing ` R` / ` T` (python-can, candump -x)
// Hex is accepted in either case. A trailing `\r` (CRLF files) and trailing blanks are ignored.
// Lines that do not start with `(` are not frames: kind `ignored` (canplayer ignores them too).
// What a log does with them is the log reader's decision (log_reader.hpp: an error by default).
// 5-digit CAN XL ids are reported as unsupported. Never throws, never allocates.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "derail/candump/logged_frame.hpp"

namespace derail::candump {

enum class LineError : std::uint8_t {
  none,
  line_too_long,
  timestamp_not_closed,
  timestamp_not_decimal,
  timestamp_fraction_digits,
  timestamp_out_of_range,
  missing_interface,
  interface_too_long,
  interface_invalid,
  missing_frame,
  missing_hash,
  id_length,
  can_xl_unsupported,
  id_not_hex,
  standard_id_out_of_range,
  extended_id_out_of_range,
  error_frame_flags,
  error_frame_remote,
  error_frame_fd,
  data_not_hex,
  data_odd_digits,
  data_bad_separator,
  data_too_long,
  remote_length,
  fd_flags_missing,
  raw_dlc_invalid,
  trailing_text,
  // Not from parse_line: a log reader's verdict on a line parse_line ignores (log_reader.hpp).
  not_a_frame,
  // Not from parse_line: the stream's clock rule (frame_stream.hpp, ReadOptions).
  time_goes_backwards,
};

// The reason in words, e.g. "data has odd number of hex digits".
std::string_view to_string(LineError error);

enum class LineKind : std::uint8_t { frame, ignored, error };

struct LineParse {
  LineKind kind = LineKind::ignored;
  LineError error = LineError::none;  // set when kind == error
  LoggedFrame frame;                  // set when kind == frame
};

// Longest line accepted: an FD frame with 64 dot-separated bytes and every field at its longest
// fits in well under this.
inline constexpr std::size_t kMaxLineLength = 512;

// `line` without its '\n' (a trailing '\r' is allowed).
LineParse parse_line(std::string_view line);

}  // namespace derail::candump
