// Helper for python_can_oracle.py: `dump LOG` prints every frame our reader parses, one per
// line; `generate LOG [--ns]` writes a fixed set of frames with our writer and prints them the
// same way. Line: time_ns iface kind id extended fd fd_flags len direction data_hex
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"

using namespace derail::candump;

namespace {

const char* kind_name(FrameKind k) {
  switch (k) {
    case FrameKind::data: return "data";
    case FrameKind::remote: return "remote";
    case FrameKind::error: return "error";
  }
  return "?";
}

const char* direction_name(Direction d) {
  switch (d) {
    case Direction::rx: return "rx";
    case Direction::tx: return "tx";
    case Direction::unspecified: break;
  }
  return "-";
}

void print(const LoggedFrame& f) {
  const std::string iface(f.iface.view());
  std::printf("%lld %s %s %X %d %d %d %d %s ", static_cast<long long>(f.time_ns), iface.c_str(), kind_name(f.kind),
              f.id, f.extended ? 1 : 0, f.fd ? 1 : 0, f.fd_flags, f.len, direction_name(f.direction));
  for (std::size_t i = 0; i < f.len && f.kind != FrameKind::remote; ++i) std::printf("%02X", f.data[i]);
  std::printf("-\n");
}

LoggedFrame make(std::int64_t t, const char* iface, FrameKind kind, std::uint32_t id, bool extended,
                 std::vector<std::uint8_t> bytes, Direction dir, bool fd = false, std::uint8_t flags = 0) {
  LoggedFrame f;
  f.time_ns = t;
  f.iface.assign(iface);
  f.kind = kind;
  f.id = id;
  f.extended = extended;
  f.fd = fd;
  f.fd_flags = flags;
  f.direction = dir;
  for (const std::uint8_t b : bytes) f.data[f.len++] = b;
  return f;
}

std::vector<LoggedFrame> generated_frames(bool ns) {
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  const std::int64_t sub = ns ? 789 : 0;  // sub-microsecond part only in the 9-digit log
  std::vector<LoggedFrame> v;
  v.push_back(make(t0 + 123'456'000 + sub, "vcan0", FrameKind::data, 0x110, false, {}, Direction::unspecified));
  v.push_back(make(t0 + 123'457'000, "vcan0", FrameKind::data, 0x120, false, {0xDE, 0xAD, 0xBE, 0xEF}, Direction::rx));
  v.push_back(
      make(t0 + 223'457'000 + sub, "can1", FrameKind::data, 0x7FF, false, {0, 1, 2, 3, 4, 5, 6, 0xFF}, Direction::tx));
  v.push_back(make(t0 + 323'458'000 + sub, "vcan0", FrameKind::data, 0x1FFFFFFF, true, {0x55}, Direction::rx));
  v.push_back(make(t0 + 423'000'000, "vcan0", FrameKind::data, 0x00000123, true, {}, Direction::unspecified));
  LoggedFrame remote = make(t0 + 523'000'000, "vcan0", FrameKind::remote, 0x121, false, {}, Direction::rx);
  remote.len = 5;
  v.push_back(remote);
  v.push_back(make(t0 + 623'000'000, "vcan0", FrameKind::remote, 0x1ABCDE, true, {}, Direction::tx));
  std::vector<std::uint8_t> fd_bytes(64);
  for (std::size_t i = 0; i < fd_bytes.size(); ++i) fd_bytes[i] = static_cast<std::uint8_t>(i * 3);
  v.push_back(make(t0 + 723'000'000, "vcan0", FrameKind::data, 0x230, false, fd_bytes, Direction::rx, true, kCanFdBrs));
  v.push_back(make(t0 + 823'000'000, "vcan0", FrameKind::data, 0x1234567, true, {1, 2, 3}, Direction::tx, true,
                   kCanFdBrs | kCanFdEsi));
  // python-can recognises error frames by CAN_ERR_BUSERROR (0x80).
  v.push_back(
      make(t0 + 923'000'000, "vcan0", FrameKind::error, 0x80, false, {0, 0, 0, 0, 0, 0, 0, 0}, Direction::unspecified));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s dump LOG | generate LOG [--ns]\n", argv[0]);
    return 2;
  }
  const std::string_view mode = argv[1];
  const std::string path = argv[2];
  if (mode == "dump") {
    // can-utils passes over comment lines: so does the oracle's reading (the option for it).
    ReadOptions skip_comments;
    skip_comments.skip_non_frame_lines = true;
    const LoadedLog log = load_log(path, skip_comments);
    if (!log.ok()) {
      for (const LineErrorAt& e : log.line_errors) std::fprintf(stderr, "%s\n", e.message().c_str());
      if (!log.io_error.empty()) std::fprintf(stderr, "%s\n", log.io_error.c_str());
      return 1;
    }
    for (const LoggedFrame& f : log.frames) print(f);
    return 0;
  }
  if (mode == "generate") {
    const bool ns = argc > 3 && std::string_view(argv[3]) == "--ns";
    const std::vector<LoggedFrame> frames = generated_frames(ns);
    WriteOptions options;
    options.precision = ns ? TimestampPrecision::nanoseconds : TimestampPrecision::microseconds;
    const WriteResult r = write_log_atomically(path, frames, options);
    if (!r.ok()) {
      std::fprintf(stderr, "%s\n", r.error.c_str());
      return 1;
    }
    for (const LoggedFrame& f : frames) print(f);
    return 0;
  }
  std::fprintf(stderr, "unknown mode %s\n", argv[1]);
  return 2;
}
