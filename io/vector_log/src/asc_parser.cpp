#include "derail/vector_log/asc_parser.hpp"

#include <array>
#include <cctype>
#include <cstdio>
#include <limits>

#include "derail/vector_log/vector_time.hpp"

namespace derail::vector_log {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;
constexpr std::uint32_t kMaxChannel = 65535;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The next blank-separated word of `text` (empty at the end); `text` keeps what follows it.
std::string_view next_word(std::string_view& text) {
  std::size_t i = 0;
  while (i < text.size() && is_blank(text[i])) ++i;
  std::size_t j = i;
  while (j < text.size() && !is_blank(text[j])) ++j;
  const std::string_view word = text.substr(i, j - i);
  text.remove_prefix(j);
  return word;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

int digit_value(char c, int base) {
  int v = 99;
  if (c >= '0' && c <= '9') v = c - '0';
  if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
  if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
  return v < base ? v : -1;
}

// A number in `base` of at most `max` (and at most 10 digits); false otherwise.
bool parse_number(std::string_view s, int base, std::uint32_t max, std::uint32_t& v) {
  if (s.empty() || s.size() > 10) return false;
  std::uint64_t acc = 0;
  for (const char c : s) {
    const int d = digit_value(c, base);
    if (d < 0) return false;
    acc = acc * static_cast<std::uint64_t>(base) + static_cast<std::uint64_t>(d);
  }
  if (acc > max) return false;
  v = static_cast<std::uint32_t>(acc);
  return true;
}

// Seconds with up to 9 fraction digits, exactly, as nanoseconds.
bool parse_seconds(std::string_view s, std::int64_t& ns) {
  const std::size_t dot = s.find('.');
  const std::string_view whole = s.substr(0, dot);
  const std::string_view frac = dot == std::string_view::npos ? std::string_view() : s.substr(dot + 1);
  if (whole.empty() || whole.size() > 10 || (dot != std::string_view::npos && (frac.empty() || frac.size() > 9))) {
    return false;
  }
  std::int64_t seconds = 0;
  for (const char c : whole) {
    if (c < '0' || c > '9') return false;
    seconds = seconds * 10 + (c - '0');
  }
  std::int64_t fraction = 0, scale = kNsPerSecond;
  for (const char c : frac) {
    if (c < '0' || c > '9') return false;
    scale /= 10;
    fraction += (c - '0') * scale;
  }
  ns = seconds * kNsPerSecond + fraction;
  return true;
}

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

AscLine error_line(AscError e) {
  AscLine r;
  r.kind = AscLineKind::error;
  r.error = e;
  return r;
}

AscLine kind_line(AscLineKind k) {
  AscLine r;
  r.kind = k;
  return r;
}

// The data bytes of a `d` frame: `len` numbers in `base`; what follows them is ignored
// (CANalyzer's `Length = ... BitCount = ... ID = ...`).
AscError parse_data(std::string_view rest, int base, candump::LoggedFrame& f) {
  for (std::size_t i = 0; i < f.len; ++i) {
    const std::string_view word = next_word(rest);
    std::uint32_t byte = 0;
    if (word.empty()) return AscError::data_missing;
    if (word.size() > (base == 16 ? 2U : 3U) || !parse_number(word, base, 0xFF, byte)) return AscError::bad_data;
    f.data[i] = static_cast<std::uint8_t>(byte);
  }
  return AscError::none;
}

}  // namespace

std::string_view to_string(AscError error) {
  switch (error) {
    case AscError::none: return "no error";
    case AscError::line_too_long: return "line longer than 4096 characters";
    case AscError::not_asc_line: return "not an ASC line (header, comment, trigger block or timestamped line)";
    case AscError::bad_date: return "date is not `weekday month day h:m:s[.fraction] [am|pm] year`";
    case AscError::bad_base: return "base line is not `base hex|dec [timestamps absolute|relative]`";
    case AscError::bad_time: return "timestamp is not seconds with up to 9 decimals";
    case AscError::time_out_of_range: return "timestamp out of range";
    case AscError::bad_channel: return "channel is not a number from 1 to 65535";
    case AscError::bad_id: return "identifier is not a number in the file's base (with `x` for extended)";
    case AscError::id_out_of_range: return "identifier out of range (0x7FF standard, 0x1FFFFFFF extended)";
    case AscError::bad_direction: return "direction is not Rx or Tx";
    case AscError::bad_frame_type: return "frame type is not d (data) or r (remote)";
    case AscError::bad_length: return "length is not 0..15 (data) or 0..8 (remote)";
    case AscError::bad_data: return "data byte is not a number 0..255 in the file's base";
    case AscError::data_missing: return "fewer data bytes than the length says";
  }
  return "unknown error";
}

AscLine AscParser::parse(std::string_view line) {
  if (line.size() > kMaxAscLineLength) return error_line(AscError::line_too_long);
  line = trimmed(line);
  if (line.empty()) return kind_line(AscLineKind::header);
  if (line.front() >= '0' && line.front() <= '9') return parse_timestamped(line);
  return parse_text(line);
}

AscLine AscParser::parse_text(std::string_view line) {
  if (line.starts_with("//")) return kind_line(AscLineKind::header);
  std::string_view rest = line;
  const std::string_view first = next_word(rest);
  if (iequals(first, "date")) {
    std::int64_t ns = 0;
    if (!parse_vector_date(rest, ns)) return error_line(AscError::bad_date);
    if (!have_block_start_) start_ns_ = ns;
    return kind_line(AscLineKind::header);
  }
  if (iequals(first, "base")) {
    const std::string_view b = next_word(rest);
    if (!iequals(b, "hex") && !iequals(b, "dec")) return error_line(AscError::bad_base);
    base_ = iequals(b, "hex") ? 16 : 10;
    const std::string_view ts = next_word(rest);
    if (ts.empty()) return kind_line(AscLineKind::header);
    const std::string_view format = next_word(rest);
    if (!iequals(ts, "timestamps") || (!iequals(format, "absolute") && !iequals(format, "relative")) ||
        !next_word(rest).empty()) {
      return error_line(AscError::bad_base);
    }
    relative_ = iequals(format, "relative");
    return kind_line(AscLineKind::header);
  }
  const std::string_view second = next_word(rest);
  if ((iequals(first, "internal") && iequals(second, "events")) ||
      (iequals(first, "no") && iequals(second, "internal"))) {
    return kind_line(AscLineKind::header);
  }
  if (iequals(first, "end") && iequals(second, "triggerblock")) return kind_line(AscLineKind::header);
  if (iequals(first, "begin") && iequals(second, "triggerblock")) {
    previous_ns_ = 0;
    if (trimmed(rest).empty()) return kind_line(AscLineKind::header);
    std::int64_t ns = 0;
    if (!parse_vector_date(rest, ns)) return error_line(AscError::bad_date);
    start_ns_ = ns;
    have_block_start_ = true;
    return kind_line(AscLineKind::header);
  }
  return error_line(AscError::not_asc_line);
}

AscLine AscParser::parse_timestamped(std::string_view line) {
  std::string_view rest = line;
  std::int64_t t = 0;
  if (!parse_seconds(next_word(rest), t)) return error_line(AscError::bad_time);
  if (relative_) t += previous_ns_;
  previous_ns_ = t;
  if (start_ns_ > std::numeric_limits<std::int64_t>::max() - t) return error_line(AscError::time_out_of_range);
  const std::string_view channel = next_word(rest);
  // `CANFD`, `CAN 1 Status:`, `SV:`, `Start of measurement`, J1939 ...: events, not classic frames.
  if (!all_digits(channel)) return kind_line(AscLineKind::event);
  return parse_frame(start_ns_ + t, channel, rest);
}

AscLine AscParser::parse_frame(std::int64_t time_ns, std::string_view channel, std::string_view rest) const {
  std::uint32_t ch = 0;
  if (!parse_number(channel, 10, kMaxChannel, ch) || ch == 0) return error_line(AscError::bad_channel);
  AscLine r;
  r.kind = AscLineKind::frame;
  candump::LoggedFrame& f = r.frame;
  f.time_ns = time_ns;
  std::array<char, 16> name{};
  const int n = std::snprintf(name.data(), name.size(), "can%u", ch - 1);
  (void)f.iface.assign(std::string_view(name.data(), static_cast<std::size_t>(n)));
  std::string_view id = next_word(rest);
  if (id.size() >= 10 && iequals(id.substr(0, 10), "errorframe")) {
    f.kind = candump::FrameKind::error;  // CANalyzer's details (ECC, bit position) are not kept
    return r;
  }
  const std::string_view dir = next_word(rest);
  if (dir != "Rx" && dir != "Tx") return kind_line(AscLineKind::event);  // `1  Statistic: ...` and the like
  f.direction = dir == "Tx" ? candump::Direction::tx : candump::Direction::rx;
  f.extended = !id.empty() && (id.back() == 'x' || id.back() == 'X');
  if (f.extended) id.remove_suffix(1);
  if (!parse_number(id, base_, 0xFFFFFFFFU, f.id)) return error_line(AscError::bad_id);
  if (f.id > (f.extended ? candump::kMaxExtendedId : candump::kMaxStandardId)) {
    return error_line(AscError::id_out_of_range);
  }
  const std::string_view type = next_word(rest);
  std::uint32_t dlc = 0;
  if (type == "r" || type == "R") {
    f.kind = candump::FrameKind::remote;
    std::string_view after = rest;
    if (const std::string_view len = next_word(after); !len.empty() && digit_value(len.front(), base_) >= 0) {
      if (!parse_number(len, base_, candump::kMaxClassicDataLength, dlc)) return error_line(AscError::bad_length);
    }
    f.len = static_cast<std::uint8_t>(dlc);
    return r;
  }
  if (type != "d" && type != "D") return error_line(AscError::bad_frame_type);
  if (!parse_number(next_word(rest), base_, 15, dlc)) return error_line(AscError::bad_length);
  f.len = static_cast<std::uint8_t>(dlc > candump::kMaxClassicDataLength ? candump::kMaxClassicDataLength : dlc);
  f.raw_dlc = static_cast<std::uint8_t>(dlc > candump::kMaxClassicDataLength ? dlc : 0);
  if (const AscError e = parse_data(rest, base_, f); e != AscError::none) return error_line(e);
  return r;
}

}  // namespace derail::vector_log
