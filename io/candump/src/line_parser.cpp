#include "derail/candump/line_parser.hpp"

#include <cstddef>

namespace derail::candump {
namespace {

// The int64 nanosecond range: INT64_MAX = 9'223'372'036.854'775'807 s.
constexpr std::uint64_t kMaxSeconds = 9'223'372'036ULL;
constexpr std::uint64_t kMaxFractionAtMaxSeconds = 854'775'807ULL;

// string_view::substr without its out_of_range throw (freestanding: no exceptions); `pos` is
// always within `s` here.
constexpr std::string_view part(std::string_view s, std::size_t pos, std::size_t n = std::string_view::npos) {
  const std::size_t rest = s.size() - pos;
  return {s.data() + pos, n < rest ? n : rest};
}

constexpr bool is_blank(char c) { return c == ' ' || c == '\t'; }
constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }

// 0..15, or 16 for a character that is not a hex digit (like can-utils' asc2nibble).
constexpr unsigned nibble(char c) {
  if (c >= '0' && c <= '9') return static_cast<unsigned>(c - '0');
  if (c >= 'A' && c <= 'F') return static_cast<unsigned>(c - 'A' + 10);
  if (c >= 'a' && c <= 'f') return static_cast<unsigned>(c - 'a' + 10);
  return 16;
}

LineParse fail(LineError error) {
  LineParse r;
  r.kind = LineKind::error;
  r.error = error;
  return r;
}

// `(seconds.fraction)` at the start of `s`; advances `pos` past ')'.
LineError parse_timestamp(std::string_view s, std::size_t& pos, std::int64_t& time_ns) {
  pos = 1;
  std::uint64_t seconds = 0;
  std::size_t seconds_digits = 0;
  bool too_big = false;
  while (pos < s.size() && is_digit(s[pos])) {
    seconds = seconds * 10 + static_cast<unsigned>(s[pos] - '0');
    if (seconds > kMaxSeconds) {
      too_big = true;
      seconds = kMaxSeconds;  // keeps the loop from overflowing; the line is rejected anyway
    }
    ++pos;
    ++seconds_digits;
  }
  if (seconds_digits == 0 || pos >= s.size() || s[pos] != '.') {
    if (pos >= s.size() || is_blank(s[pos])) return LineError::timestamp_not_closed;
    return LineError::timestamp_not_decimal;
  }
  ++pos;
  std::uint64_t fraction = 0;
  std::size_t fraction_digits = 0;
  while (pos < s.size() && is_digit(s[pos])) {
    if (fraction_digits < 9) fraction = fraction * 10 + static_cast<unsigned>(s[pos] - '0');
    ++pos;
    ++fraction_digits;
  }
  if (pos >= s.size() || is_blank(s[pos])) return LineError::timestamp_not_closed;
  if (s[pos] != ')') return LineError::timestamp_not_decimal;
  ++pos;
  if (fraction_digits != 6 && fraction_digits != 9) return LineError::timestamp_fraction_digits;
  if (too_big) return LineError::timestamp_out_of_range;
  if (fraction_digits == 6) fraction *= 1000;
  if (seconds == kMaxSeconds && fraction > kMaxFractionAtMaxSeconds) return LineError::timestamp_out_of_range;
  time_ns = static_cast<std::int64_t>(seconds * 1'000'000'000ULL + fraction);
  return LineError::none;
}

// The id before '#': 3 digits standard, 8 digits extended or error frame.
LineError parse_id(std::string_view id, LoggedFrame& f) {
  if (id.size() == 5) return LineError::can_xl_unsupported;
  if (id.size() != 3 && id.size() != 8) return LineError::id_length;
  std::uint32_t value = 0;
  for (const char c : id) {
    const unsigned n = nibble(c);
    if (n > 15) return LineError::id_not_hex;
    value = (value << 4) | n;
  }
  if (id.size() == 3) {
    if (value > kMaxStandardId) return LineError::standard_id_out_of_range;
    f.id = value;
    return LineError::none;
  }
  if ((value & kCanErrFlag) != 0) {
    if ((value & ~(kCanErrFlag | kMaxExtendedId)) != 0) return LineError::error_frame_flags;
    f.kind = FrameKind::error;
    f.id = value & kMaxExtendedId;
    return LineError::none;
  }
  if (value > kMaxExtendedId) return LineError::extended_id_out_of_range;
  f.extended = true;
  f.id = value;
  return LineError::none;
}

// `_X` after 8 classic bytes: raw DLC 9..15.
LineError parse_raw_dlc(std::string_view rest, LoggedFrame& f) {
  if (rest.size() != 2 || rest[0] != '_') return LineError::raw_dlc_invalid;
  const unsigned n = nibble(rest[1]);
  if (n < 9 || n > 15) return LineError::raw_dlc_invalid;
  f.raw_dlc = static_cast<std::uint8_t>(n);
  return LineError::none;
}

// `R`, `R<len>`, `R8_<dlc>`.
LineError parse_remote(std::string_view rest, LoggedFrame& f) {
  f.kind = FrameKind::remote;
  if (rest.size() == 1) return LineError::none;
  if (rest[1] < '0' || rest[1] > '8') return LineError::remote_length;
  f.len = static_cast<std::uint8_t>(rest[1] - '0');
  if (rest.size() == 2) return LineError::none;
  if (rest[2] != '_') return LineError::remote_length;
  if (f.len != kMaxClassicDataLength) return LineError::raw_dlc_invalid;
  return parse_raw_dlc(part(rest, 2), f);
}

// Hex pairs with optional single '.' separators; classic frames may end in `_<dlc>`.
LineError parse_data(std::string_view s, std::size_t max_len, LoggedFrame& f) {
  std::size_t len = 0;
  bool after_dot = false;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '.') {
      if (after_dot) return LineError::data_bad_separator;
      after_dot = true;
      ++i;
      continue;
    }
    if (c == '_') {
      if (f.fd || f.kind == FrameKind::error || len != kMaxClassicDataLength) return LineError::raw_dlc_invalid;
      f.len = static_cast<std::uint8_t>(len);
      return parse_raw_dlc(part(s, i), f);
    }
    const unsigned hi = nibble(c);
    if (hi > 15) return LineError::data_not_hex;
    if (i + 1 >= s.size() || s[i + 1] == '_') return LineError::data_odd_digits;
    if (s[i + 1] == '.') return LineError::data_bad_separator;
    const unsigned lo = nibble(s[i + 1]);
    if (lo > 15) return LineError::data_not_hex;
    if (len == max_len) return LineError::data_too_long;
    f.data[len++] = static_cast<std::uint8_t>((hi << 4) | lo);
    after_dot = false;
    i += 2;
  }
  f.len = static_cast<std::uint8_t>(len);
  return LineError::none;
}

LineError parse_frame(std::string_view token, LoggedFrame& f) {
  const std::size_t hash = token.find('#');
  if (hash == std::string_view::npos) return LineError::missing_hash;
  if (const LineError e = parse_id(part(token, 0, hash), f); e != LineError::none) return e;
  const std::string_view rest = part(token, hash + 1);
  if (!rest.empty() && (rest[0] == 'R' || rest[0] == 'r')) {
    if (f.kind == FrameKind::error) return LineError::error_frame_remote;
    return parse_remote(rest, f);
  }
  if (!rest.empty() && rest[0] == '#') {
    if (f.kind == FrameKind::error) return LineError::error_frame_fd;
    if (rest.size() < 2 || nibble(rest[1]) > 15) return LineError::fd_flags_missing;
    f.fd = true;
    f.fd_flags = static_cast<std::uint8_t>(nibble(rest[1]));
    return parse_data(part(rest, 2), kMaxFdDataLength, f);
  }
  return parse_data(rest, kMaxClassicDataLength, f);
}

std::string_view next_token(std::string_view s, std::size_t& pos) {
  while (pos < s.size() && is_blank(s[pos])) ++pos;
  const std::size_t start = pos;
  while (pos < s.size() && !is_blank(s[pos])) ++pos;
  return part(s, start, pos - start);
}

}  // namespace

std::string_view to_string(LineError error) {
  switch (error) {
    case LineError::none: return "no error";
    case LineError::line_too_long: return "line longer than 512 characters";
    case LineError::timestamp_not_closed: return "timestamp is not closed with ')'";
    case LineError::timestamp_not_decimal: return "timestamp must be (seconds.fraction) in decimal digits";
    case LineError::timestamp_fraction_digits: return "timestamp fraction must have 6 or 9 digits";
    case LineError::timestamp_out_of_range: return "timestamp too large";
    case LineError::missing_interface: return "interface name missing after the timestamp";
    case LineError::interface_too_long: return "interface name longer than 15 characters";
    case LineError::interface_invalid: return "interface name has a control character";
    case LineError::missing_frame: return "frame missing after the interface name";
    case LineError::missing_hash: return "frame has no '#' after the id";
    case LineError::id_length: return "id must have 3 (standard) or 8 (extended) hex digits";
    case LineError::can_xl_unsupported: return "CAN XL frames (5-digit id) are not supported";
    case LineError::id_not_hex: return "id has a character that is not a hex digit";
    case LineError::standard_id_out_of_range: return "standard id above 0x7FF";
    case LineError::extended_id_out_of_range: return "extended id above 0x1FFFFFFF";
    case LineError::error_frame_flags: return "error frame id has flag bits besides CAN_ERR_FLAG";
    case LineError::error_frame_remote: return "error frame cannot be a remote frame";
    case LineError::error_frame_fd: return "error frame cannot be a CAN FD frame";
    case LineError::data_not_hex: return "data has a character that is not a hex digit";
    case LineError::data_odd_digits: return "data has odd number of hex digits";
    case LineError::data_bad_separator: return "'.' separator must stand between whole bytes";
    case LineError::data_too_long: return "data longer than the frame allows (8 bytes, 64 for CAN FD)";
    case LineError::remote_length: return "remote frame length must be one digit 0..8";
    case LineError::fd_flags_missing: return "CAN FD frame needs a hex flags digit after '##'";
    case LineError::raw_dlc_invalid: return "raw DLC '_X' must be 9..F and follow exactly 8 classic bytes";
    case LineError::trailing_text: return "unexpected text after the frame";
    case LineError::not_a_frame: return "not a frame (a candump line starts with '(seconds.fraction)')";
    case LineError::time_goes_backwards:
      return "timestamp earlier than the previous frame's (a clock step: --accept-clock-steps takes it as one)";
  }
  return "unknown line error";
}

LineParse parse_line(std::string_view line) {
  if (line.empty() || line.front() != '(') return {};  // not a frame line: ignored
  if (line.size() > kMaxLineLength) return fail(LineError::line_too_long);
  while (is_blank(line.back()) || line.back() == '\r') line.remove_suffix(1);  // stops at '('

  LineParse r;
  r.kind = LineKind::frame;
  std::size_t pos = 0;
  if (const LineError e = parse_timestamp(line, pos, r.frame.time_ns); e != LineError::none) return fail(e);
  if (pos >= line.size() || !is_blank(line[pos])) return fail(LineError::missing_interface);

  const std::string_view iface = next_token(line, pos);
  if (iface.empty()) return fail(LineError::missing_interface);
  if (iface.size() > kMaxInterfaceNameLength) return fail(LineError::interface_too_long);
  if (!r.frame.iface.assign(iface)) return fail(LineError::interface_invalid);

  const std::string_view frame = next_token(line, pos);
  if (frame.empty()) return fail(LineError::missing_frame);
  if (const LineError e = parse_frame(frame, r.frame); e != LineError::none) return fail(e);

  const std::string_view direction = next_token(line, pos);
  if (direction.size() == 1 && (direction[0] == 'R' || direction[0] == 'r')) {
    r.frame.direction = Direction::rx;
  } else if (direction.size() == 1 && (direction[0] == 'T' || direction[0] == 't')) {
    r.frame.direction = Direction::tx;
  } else if (!direction.empty()) {
    return fail(LineError::trailing_text);
  }
  if (!next_token(line, pos).empty()) return fail(LineError::trailing_text);
  return r;
}

}  // namespace derail::candump
