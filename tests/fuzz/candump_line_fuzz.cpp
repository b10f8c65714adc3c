// libFuzzer target: parsing candump log lines.
//
// The input is one line (without its '\n'; any bytes, '\n' and NUL included) given to
// parse_line as a string_view over the fuzzer's own buffer, so ASan sees any read past it.
// Checked, besides no crash and no UB (ASan/UBSan):
//  - the result is consistent: a frame has no error, an error has a reason, an ignored line
//    is one that does not start with '(';
//  - an accepted frame passes check_frame, and format_line then parse_line gives the same frame
//    (nanosecond precision keeps the time exactly; microsecond precision gives the time
//    truncated to microseconds and nothing else changed);
//  - the formatted line is canonical: formatting the re-parsed frame gives the same bytes;
//  - to_can_frame / from_can_frame agree with the frame's kind.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <tuple>

#include "derail/candump/can_frame_conversion.hpp"
#include "derail/candump/frame_check.hpp"
#include "derail/candump/line_format.hpp"
#include "derail/candump/line_parser.hpp"

namespace {

using namespace derail::candump;

[[noreturn]] void fail(const char* what, std::string_view line) {
  std::fprintf(stderr, "INVARIANT VIOLATED: %s\n  line (%zu bytes): \"", what, line.size());
  for (const char c : line) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7F && c != '"' && c != '\\') {
      std::fputc(c, stderr);
    } else {
      std::fprintf(stderr, "\\x%02X", static_cast<unsigned>(u));
    }
  }
  std::fprintf(stderr, "\"\n");
  std::abort();
}

#define FUZZ_CHECK(cond, line)      \
  do {                              \
    if (!(cond)) fail(#cond, line); \
  } while (0)

// Formats `f`; returns the line without its '\n'. `buffer` holds kMaxFormattedLineLength.
std::string_view format(const LoggedFrame& f, TimestampPrecision precision, char* buffer, std::string_view line) {
  const FormattedLine out = format_line(f, precision, buffer);
  FUZZ_CHECK(out.ok(), line);
  FUZZ_CHECK(out.size >= 2 && out.size <= kMaxFormattedLineLength, line);
  FUZZ_CHECK(buffer[out.size - 1] == '\n', line);
  const std::string_view text(buffer, out.size - 1);
  FUZZ_CHECK(text.find('\n') == std::string_view::npos, line);
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  const LineParse p = parse_line(line);
  std::ignore = to_string(p.error);

  switch (p.kind) {
    case LineKind::ignored:
      FUZZ_CHECK(line.empty() || line.front() != '(', line);
      FUZZ_CHECK(p.error == LineError::none, line);
      return 0;
    case LineKind::error:
      FUZZ_CHECK(p.error != LineError::none, line);
      FUZZ_CHECK(!line.empty() && line.front() == '(', line);
      FUZZ_CHECK(p.frame == LoggedFrame{}, line);  // nothing half-parsed leaks out
      return 0;
    case LineKind::frame: break;
  }
  FUZZ_CHECK(p.error == LineError::none, line);
  FUZZ_CHECK(line.size() <= kMaxLineLength, line);
  const LoggedFrame& f = p.frame;
  FUZZ_CHECK(check_frame(f) == FrameError::none, line);

  // Nanoseconds: the exact round trip.
  char ns_buffer[kMaxFormattedLineLength];
  const std::string_view ns_line = format(f, TimestampPrecision::nanoseconds, ns_buffer, line);
  const LineParse again = parse_line(ns_line);
  FUZZ_CHECK(again.kind == LineKind::frame, ns_line);
  FUZZ_CHECK(again.frame == f, ns_line);
  char ns_buffer2[kMaxFormattedLineLength];
  FUZZ_CHECK(format(again.frame, TimestampPrecision::nanoseconds, ns_buffer2, ns_line) == ns_line, ns_line);

  // Microseconds (candump -l): the time truncated, everything else kept.
  char us_buffer[kMaxFormattedLineLength];
  const std::string_view us_line = format(f, TimestampPrecision::microseconds, us_buffer, line);
  const LineParse us = parse_line(us_line);
  FUZZ_CHECK(us.kind == LineKind::frame, us_line);
  LoggedFrame truncated = f;
  truncated.time_ns = f.time_ns - f.time_ns % 1000;
  FUZZ_CHECK(us.frame == truncated, us_line);
  char us_buffer2[kMaxFormattedLineLength];
  FUZZ_CHECK(format(us.frame, TimestampPrecision::microseconds, us_buffer2, us_line) == us_line, us_line);

  // Conversion to the codec's classic frame: only standard-id classic data frames convert.
  const CanFrameConversion c = to_can_frame(f);
  std::ignore = to_string(c.error);
  const bool convertible = f.kind == FrameKind::data && !f.fd && !f.extended;
  FUZZ_CHECK(c.ok() == convertible, line);
  if (c.ok()) {
    FUZZ_CHECK(c.frame.id == f.id && c.frame.dlc == f.len, line);
    FUZZ_CHECK(std::memcmp(c.frame.data.data(), f.data.data(), c.frame.data.size()) == 0, line);
    const LoggedFrame back = from_can_frame(c.frame, f.time_ns, f.iface, f.direction);
    LoggedFrame expected = f;
    expected.raw_dlc = 0;  // CanFrame keeps the DLC as a length (0..8) only
    FUZZ_CHECK(back == expected, line);
  }
  return 0;
}
