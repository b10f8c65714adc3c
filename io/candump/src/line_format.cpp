#include "derail/candump/line_format.hpp"

#include <cstdint>

#include "derail/candump/decimal.hpp"

namespace derail::candump {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

class LineBuilder {
 public:
  explicit LineBuilder(char* out) : out_(out) {}
  void put(char c) { out_[size_++] = c; }
  void put(std::string_view s) {
    for (const char c : s) put(c);
  }
  void hex(std::uint32_t value, int digits) {
    for (int d = digits - 1; d >= 0; --d) put(kHex[(value >> (4 * d)) & 0xFU]);
  }
  // Decimal, zero-padded to at least `width` digits.
  void decimal(std::uint64_t value, int width) {
    put_decimal(value, width, [this](char c) { put(c); });
  }
  std::size_t size() const { return size_; }

 private:
  char* out_;
  std::size_t size_ = 0;
};

void put_frame(const LoggedFrame& f, LineBuilder& b) {
  if (f.kind == FrameKind::error) {
    b.hex(kCanErrFlag | f.id, 8);
  } else if (f.extended) {
    b.hex(f.id, 8);
  } else {
    b.hex(f.id, 3);
  }
  b.put('#');
  if (f.kind == FrameKind::remote) {
    b.put('R');
    // candump prints the requested length only when it is not zero.
    if (f.len != 0) b.put(static_cast<char>('0' + f.len));
    if (f.raw_dlc != 0) {
      b.put('_');
      b.hex(f.raw_dlc, 1);
    }
    return;
  }
  if (f.fd) {
    b.put('#');
    b.hex(f.fd_flags, 1);
  }
  for (std::size_t i = 0; i < f.len; ++i) b.hex(f.data[i], 2);
  if (f.raw_dlc != 0) {
    b.put('_');
    b.hex(f.raw_dlc, 1);
  }
}

}  // namespace

FormattedLine format_line(const LoggedFrame& frame, TimestampPrecision precision, char* out) {
  FormattedLine r;
  r.error = check_frame(frame);
  if (!r.ok()) return r;
  LineBuilder b(out);
  const auto ns = static_cast<std::uint64_t>(frame.time_ns);
  b.put('(');
  b.decimal(ns / 1'000'000'000ULL, 10);  // candump: %010lu
  b.put('.');
  if (precision == TimestampPrecision::nanoseconds) {
    b.decimal(ns % 1'000'000'000ULL, 9);
  } else {
    b.decimal((ns % 1'000'000'000ULL) / 1000, 6);  // truncated, like a timeval
  }
  b.put(") ");
  b.put(frame.iface.view());
  b.put(' ');
  put_frame(frame, b);
  if (frame.direction == Direction::rx) b.put(" R");
  if (frame.direction == Direction::tx) b.put(" T");
  b.put('\n');
  r.size = b.size();
  return r;
}

}  // namespace derail::candump
