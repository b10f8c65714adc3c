// libFuzzer target: `derail replay` (derail::linux_port::run_monitor_replay_command) on a fuzzed candump log.
//
// Structure-aware: the fuzz bytes are decoded (FuzzedDataProvider) into log lines, so that most
// executions reach the monitor instead of stopping at the first bad line:
//   header: which configuration (none: the defaults with the built-in map; prediction off; another
//   processing mode and criteria; a fuzzed TOML text), skip_non_frame_lines, accept_clock_steps and
//   max_gap_s (when ReplayOptions has them), the timeline on or off, nanosecond or microsecond
//   timestamps, the log's first time (0, a 2020 time, near the largest time a line can hold);
//   then lines, each after a time step (a few ms, none: duplicate times, backwards up to seconds,
//   a gap of seconds to hours, exactly one tick):
//   - the monitor's inputs (0x110, 0x120, 0x121) encoded from plausible physical values with a
//     valid E2E CRC and the next alive counter (sometimes a counter repeated or skipped);
//   - frame-set ids (inputs and outputs) with a valid CRC over fuzzed bytes; any id, DLC and
//     payload; raw DLC 9..15; extended ids; error frames; CAN FD frames with flags; remote frames;
//   - comments, blank lines, text lines, lines far longer than kMaxLineLength, raw fuzz bytes,
//     the previous line again; interface names (long, odd), direction suffixes, CRLF ends.
// The log goes to a file in a private temporary directory, and the replay runs on it with an
// output file there, stdout to /dev/null and stderr to a memory stream.
//
// Virtual time is bounded: the replay ticks from the first frame to the last, so the harness
// computes from the lines an upper bound of the span the replay can tick through (the positive
// steps between consecutive frames, each at most the gap limit) and replays only logs whose bound
// is at most 2 s (the reader's checks below run on every log). With ReplayOptions::max_gap_s
// (the reader's gap rule) gaps of hours are shortened and such logs are replayed too.
//
// Checked, besides no crash, no leak and no UB (ASan/UBSan):
//  - the exit status is 0, 1 or 2; the error stream is empty on 0 and names the problem otherwise;
//  - a log the reader refuses (candump::parse_log with the replay's options: a bad line, no frame)
//    is refused (exit 2), and the message names the first bad line ("line N");
//  - a log the reader takes is replayed (exit 0, unless the fuzzed configuration is refused: then
//    exit 2 naming the configuration file); its output file is a clean candump log of output
//    frames only (ids of the frame set's outputs, DLC 8, valid E2E CRC, each id's alive counter
//    counting up by one), times non-decreasing and within the replay's ticks;
//  - the same input gives the same output byte for byte (a second run, on some inputs).
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "derail/can/frame_codec.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/candump/line_parser.hpp"
#include "derail/candump/log_reader.hpp"
#include "derail/linux_port/replay_command.hpp"
#include "derail/monitor/monitor.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kTick = derail::monitor::Monitor::kTick_ns;
constexpr std::int64_t kMaxSpan = 2 * kSecond;  // replay only logs whose span can be at most this
constexpr std::size_t kMaxLines = 600;

// Options the replay gained with its clock rule: set when this build's ReplayOptions has them.
template <class O>
bool set_clock_options(O& o, bool accept_steps, double max_gap_s) {
  bool has_gap = false;
  if constexpr (requires { o.accept_clock_steps; }) o.accept_clock_steps = accept_steps;
  if constexpr (requires { o.max_gap_s; }) {
    o.max_gap_s = max_gap_s;
    has_gap = true;
  }
  return has_gap;
}
template <class R>
void set_read_options(R& r, bool accept_steps, std::int64_t max_gap_ns) {
  if constexpr (requires { r.accept_clock_steps; }) r.accept_clock_steps = accept_steps;
  if constexpr (requires { r.max_gap_ns; }) r.max_gap_ns = max_gap_ns;
}

// The reader's clock rule (where this build's reader has it): the times it gives never go
// backwards and never jump further than the limit.
template <class R>
void check_clock_rule(const candump::LoadedLog& log, const R& ro, std::int64_t max_gap_ns) {
  if constexpr (requires { ro.max_gap_ns; }) {
    for (std::size_t i = 1; i < log.frames.size(); ++i) {
      const std::int64_t a = log.frames[i - 1].time_ns, b = log.frames[i].time_ns;
      FUZZ_CHECK_MSG(b >= a || !log.line_errors.empty(), "frame %zu at %lld after %lld", i, static_cast<long long>(b),
                     static_cast<long long>(a));
      if (b >= a)
        FUZZ_CHECK_MSG(b - a <= max_gap_ns, "frame %zu: a gap of %lld ns, limit %lld", i, static_cast<long long>(b - a),
                       static_cast<long long>(max_gap_ns));
    }
  }
}

std::string hex(const std::uint8_t* d, std::size_t n, bool dots) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (dots && i != 0) s += '.';
    s += digits[d[i] >> 4];
    s += digits[d[i] & 15];
  }
  return s;
}

struct LogBuilder {
  explicit LogBuilder(FuzzedDataProvider& provider) : p(provider) {}
  FuzzedDataProvider& p;
  bool microseconds = false;
  std::int64_t t = 0;
  std::string text;
  std::string last_line;
  std::uint8_t counter[3] = {0, 0, 0};
  std::string iface = "can0";

  std::string stamp() const {
    char buf[48];
    const std::int64_t s = t / kSecond;
    const std::int64_t ns = t % kSecond;
    if (t < 0) {
      std::snprintf(buf, sizeof buf, "(-%" PRId64 ".%06" PRId64 ")", -s, -ns / 1000);
    } else if (microseconds) {
      std::snprintf(buf, sizeof buf, "(%010" PRId64 ".%06" PRId64 ")", s, ns / 1000);
    } else {
      std::snprintf(buf, sizeof buf, "(%" PRId64 ".%09" PRId64 ")", s, ns);
    }
    return buf;
  }

  // Saturating: a log may start near the largest time a line can hold.
  void advance(std::int64_t d) {
    if (__builtin_add_overflow(t, d, &t)) t = d > 0 ? std::numeric_limits<std::int64_t>::max() : 0;
  }

  void step_time() {
    switch (p.ConsumeIntegralInRange<int>(0, 9)) {
      case 0:
      case 1:
      case 2:
      case 3: advance(p.ConsumeIntegralInRange<std::int64_t>(0, 20'000'000)); break;
      case 4: break;  // the same time again
      case 5:
        advance(-p.ConsumeIntegralInRange<std::int64_t>(1, 10 * kSecond));  // backwards
        break;
      case 6:
        advance(p.ConsumeIntegralInRange<std::int64_t>(kSecond, 10 * 3600 * kSecond));  // a gap up to hours
        break;
      case 7: advance(kTick); break;
      case 8:
        advance(-p.ConsumeIntegralInRange<std::int64_t>(1, 3000));  // a few ns back (merged interfaces)
        break;
      default: advance(p.ConsumeIntegralInRange<std::int64_t>(0, 200'000)); break;
    }
  }

  void line(const std::string& body, bool timed = true) {
    std::string l = timed ? stamp() + " " + iface + " " + body : body;
    switch (p.ConsumeIntegralInRange<int>(0, 15)) {
      case 0: l += " R"; break;
      case 1: l += " T"; break;
      case 2: l += "\r"; break;
      default: break;
    }
    text += l;
    text += '\n';
    last_line = l;
  }

  static std::string id3(std::uint32_t id) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%03X", static_cast<unsigned>(id));
    return buf;
  }
  static std::string id8(std::uint32_t id) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%08X", static_cast<unsigned>(id));
    return buf;
  }

  void classic(const can::CanFrame& f, bool dots) { line(id3(f.id) + "#" + hex(f.data.data(), f.dlc, dots)); }

  // One of the monitor's inputs, from plausible physical values, with E2E.
  void input_frame() {
    const int which = p.ConsumeIntegralInRange<int>(0, 2);
    std::uint8_t& c = counter[which];
    switch (p.ConsumeIntegralInRange<int>(0, 15)) {
      case 0: break;                                                                           // repeated
      case 1: c = static_cast<std::uint8_t>(c + p.ConsumeIntegralInRange<int>(2, 15)); break;  // skipped
      default: c = static_cast<std::uint8_t>(c + 1); break;
    }
    can::EncodeResult e;
    if (which == 0) {
      can::VehicleMotion m;
      m.speed_kmh = p.ConsumeFloatingPointInRange<double>(-5.0, 700.0);
      m.accel_mps2 = p.ConsumeFloatingPointInRange<double>(-3.0, 3.0);
      m.valid = p.ConsumeIntegralInRange<int>(0, 7) != 0;
      m.counter = c;
      e = can::encode(m);
    } else if (which == 1) {
      can::TrackGeometry g;
      const int r = p.ConsumeIntegralInRange<int>(0, 3);
      g.curvature_per_m = r == 0 ? 0.0 : p.ConsumeFloatingPointInRange<double>(-1.0 / 100.0, 1.0 / 100.0);
      g.cant_mm = p.ConsumeFloatingPointInRange<double>(0.0, 200.0);
      g.valid = p.ConsumeIntegralInRange<int>(0, 7) != 0;
      g.counter = c;
      e = can::encode(g);
    } else {
      can::TrackPreview v;
      v.distance_m = p.ConsumeFloatingPointInRange<double>(0.0, 5000.0);
      v.curvature_per_m = p.ConsumeFloatingPointInRange<double>(-1.0 / 100.0, 1.0 / 100.0);
      v.cant_mm = p.ConsumeFloatingPointInRange<double>(0.0, 255.0);
      v.counter = c;
      e = can::encode(v);
    }
    classic(e.frame, p.ConsumeIntegralInRange<int>(0, 7) == 0);
  }

  // A frame-set id with a valid CRC over fuzzed bytes (signal ranges, the counter: anything).
  void frame_set_frame() {
    const auto& m = can::kFrameSet[p.ConsumeIntegralInRange<std::size_t>(0, can::kFrameSet.size() - 1)];
    can::CanFrame f;
    f.id = m.id;
    f.dlc = 8;
    for (auto& b : f.data) b = p.ConsumeIntegral<std::uint8_t>();
    f.data[0] = can::e2e_crc(f, m.e2e_data_id);
    classic(f, false);
  }

  void any_classic() {
    const std::uint32_t id =
        p.ConsumeIntegralInRange<int>(0, 3) == 0
            ? can::kFrameSet[p.ConsumeIntegralInRange<std::size_t>(0, can::kFrameSet.size() - 1)].id
            : p.ConsumeIntegralInRange<std::uint32_t>(0, 0x7FF);
    const auto len = p.ConsumeIntegralInRange<std::size_t>(0, 8);
    std::uint8_t d[8] = {};
    for (std::size_t i = 0; i < len; ++i) d[i] = p.ConsumeIntegral<std::uint8_t>();
    std::string body = id3(id) + "#" + hex(d, len, p.ConsumeBool());
    if (len == 8 && p.ConsumeIntegralInRange<int>(0, 3) == 0) {
      body += "_";
      body += "9ABCDEF"[p.ConsumeIntegralInRange<int>(0, 6)];
    }
    line(body);
  }

  void extended() {
    const std::uint32_t id = p.ConsumeBool() ? can::kFrameSet[p.ConsumeIntegralInRange<std::size_t>(0, 2)].id
                                             : p.ConsumeIntegralInRange<std::uint32_t>(0, 0x1FFFFFFF);
    const auto len = p.ConsumeIntegralInRange<std::size_t>(0, 8);
    std::uint8_t d[8] = {};
    for (std::size_t i = 0; i < len; ++i) d[i] = p.ConsumeIntegral<std::uint8_t>();
    line(id8(id) + "#" + hex(d, len, false));
  }

  void error_frame() {
    std::uint8_t d[8] = {};
    for (auto& b : d) b = p.ConsumeIntegral<std::uint8_t>();
    line(id8(0x20000000U | p.ConsumeIntegralInRange<std::uint32_t>(0, 0x1FF)) + "#" + hex(d, 8, false));
  }

  void fd() {
    static constexpr std::size_t kLens[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
    const std::size_t len = kLens[p.ConsumeIntegralInRange<std::size_t>(0, 15)];
    std::uint8_t d[64] = {};
    for (std::size_t i = 0; i < len; ++i) d[i] = p.ConsumeIntegral<std::uint8_t>();
    const std::uint32_t id = p.ConsumeBool() ? can::kFrameSet[p.ConsumeIntegralInRange<std::size_t>(0, 2)].id
                                             : p.ConsumeIntegralInRange<std::uint32_t>(0, 0x7FF);
    line(id3(id) + "##" + "0123456789ABCDEF"[p.ConsumeIntegralInRange<int>(0, 15)] + hex(d, len, p.ConsumeBool()));
  }

  void remote() {
    const std::uint32_t id = can::kFrameSet[p.ConsumeIntegralInRange<std::size_t>(0, can::kFrameSet.size() - 1)].id;
    switch (p.ConsumeIntegralInRange<int>(0, 3)) {
      case 0: line(id3(id) + "#R"); break;
      case 1: line(id3(id) + "#R" + std::to_string(p.ConsumeIntegralInRange<int>(0, 8))); break;
      case 2: line(id3(id) + "#R8_" + "9ABCDEF"[p.ConsumeIntegralInRange<int>(0, 6)]); break;
      default: line(id8(id) + "#r"); break;
    }
  }

  void not_a_frame() {
    switch (p.ConsumeIntegralInRange<int>(0, 4)) {
      case 0: line("# " + p.ConsumeRandomLengthString(60), false); break;
      case 1: line("", false); break;
      case 2: line(" \t ", false); break;
      case 3: line("candump -L can0", false); break;
      default: line(p.ConsumeRandomLengthString(40), false); break;
    }
  }

  void long_line() {
    const std::size_t n = p.ConsumeIntegralInRange<std::size_t>(400, 3000);
    switch (p.ConsumeIntegralInRange<int>(0, 2)) {
      case 0: line("# " + std::string(n, 'x'), false); break;               // a long comment
      case 1: line("110#" + std::string(n & ~std::size_t{1}, 'A')); break;  // data far too long
      default: line("110#00" + std::string(n, ' ') + " R"); break;          // blanks
    }
  }

  void odd_interface() {
    switch (p.ConsumeIntegralInRange<int>(0, 4)) {
      case 0: iface = "can0"; break;
      case 1: iface = "vcan1"; break;
      case 2: iface = "abcdefghijklmnop"; break;  // 16 characters: too long
      case 3: iface = "abcdefghijklmno"; break;   // 15: the longest
      default: iface = p.ConsumeRandomLengthString(8); break;
    }
  }

  void build() {
    while (p.remaining_bytes() > 0 && text.size() < 64 * 1024) {
      const int op = p.ConsumeIntegralInRange<int>(0, 19);
      if (op < 14) step_time();
      switch (op) {
        case 0:
        case 1:
        case 2:
        case 3:
        case 4:
        case 5:
        case 6: input_frame(); break;
        case 7:
        case 8: frame_set_frame(); break;
        case 9: any_classic(); break;
        case 10: extended(); break;
        case 11: error_frame(); break;
        case 12: fd(); break;
        case 13: remote(); break;
        case 14: not_a_frame(); break;
        case 15: long_line(); break;
        case 16: text += p.ConsumeRandomLengthString(100); break;  // raw bytes (maybe no '\n')
        case 17:
          if (!last_line.empty()) {
            text += last_line;
            text += '\n';
          }
          break;
        case 18: odd_interface(); break;
        default: microseconds = !microseconds; break;
      }
      if (std::count(text.begin(), text.end(), '\n') > static_cast<std::ptrdiff_t>(kMaxLines)) break;
    }
  }
};

// Upper bound of the virtual time a replay of `text` can tick through: the sum of the forward
// steps between consecutive frames (as the reader splits and parses the lines), each at most
// max_gap_ns. Backward steps count nothing (an error, or a clock step that moves later frames).
std::int64_t span_bound(std::string_view text, std::int64_t max_gap_ns) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  std::int64_t bound = 0;
  bool have = false;
  std::int64_t prev = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view l = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    const candump::LineParse lp = candump::parse_line(l);
    if (lp.kind != candump::LineKind::frame) continue;
    if (have && lp.frame.time_ns > prev) {
      std::int64_t d = 0;
      if (__builtin_sub_overflow(lp.frame.time_ns, prev, &d)) d = kMax;
      const std::int64_t step = std::min(d, max_gap_ns);
      bound = bound > kMax - step ? kMax : bound + step;
    }
    prev = lp.frame.time_ns;
    have = true;
  }
  return bound;
}

std::string read_whole(const std::string& path, bool& exists) {
  std::ifstream in(path, std::ios::binary);
  exists = static_cast<bool>(in);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct RunResult {
  int rc = 0;
  std::string err;
  bool out_exists = false;
  std::string out;
};

RunResult run(const linux_port::ReplayOptions& o) {
  RunResult r;
  std::remove(o.output.c_str());
  static std::FILE* null_out = std::fopen("/dev/null", "w");
  FUZZ_CHECK(null_out != nullptr);
  char* err_buf = nullptr;
  std::size_t err_size = 0;
  std::FILE* err = open_memstream(&err_buf, &err_size);
  FUZZ_CHECK(err != nullptr);
  r.rc = linux_port::run_monitor_replay_command(o, null_out, err);
  std::fclose(err);
  r.err.assign(err_buf, err_size);
  std::free(err_buf);
  if (!o.output.empty()) r.out = read_whole(o.output, r.out_exists);
  return r;
}

const char* const kConfigs[] = {
    "",
    "[prediction]\nenabled = false\n",
    "[processing]\nmode = \"duration\"\nmin_duration_s = 0.01\n[criteria]\ndrivers = [\"en14363_wheel_dq\", "
    "\"fra_wheel_unloading\"]\nalert_level = \"warning\"\n[prediction]\nenabled = false\n[inputs]\nspeed_stale_s = "
    "0.02\n",
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider p(data, size);
  const auto flags = p.ConsumeIntegral<std::uint16_t>();
  const int config_choice = flags & 3;
  const bool skip_non_frame = (flags & 4) != 0;
  const bool timeline = (flags & 8) != 0;
  const bool twice = (flags & 16) != 0;
  const bool accept_steps = (flags & 32) != 0;
  const bool with_output = (flags & 64) == 0;
  std::string config_text = config_choice < 3 ? kConfigs[config_choice] : p.ConsumeRandomLengthString(300);
  // The replay takes --max-gap-s in [1, 86400] s: 1 to 1.5 s keeps a log of hour-long gaps short.
  const double max_gap_s = 1.0 + 0.001 * p.ConsumeIntegralInRange<int>(0, 500);

  LogBuilder b{p};
  b.microseconds = (flags & 128) != 0;
  switch ((flags >> 8) & 3) {
    case 0: b.t = 0; break;
    case 1: b.t = 1'579'857'014'345'944'000LL; break;
    case 2:
      b.t = std::numeric_limits<std::int64_t>::max() - p.ConsumeIntegralInRange<std::int64_t>(0, 20 * kSecond);
      break;
    default: b.t = p.ConsumeIntegralInRange<std::int64_t>(0, 4'000'000'000LL * kSecond); break;
  }
  b.build();
  const std::string& text = b.text;

  linux_port::ReplayOptions o;
  o.input = derail::fuzz::temp_path("input.log");
  o.output = with_output ? derail::fuzz::temp_path("out.log") : std::string();
  o.quiet = !timeline;
  o.timeline_every_s = 0.25;
  o.skip_non_frame_lines = skip_non_frame;
  const bool has_gap_rule = set_clock_options(o, accept_steps, max_gap_s);
  if (!config_text.empty()) {
    o.config = derail::fuzz::temp_path("config.toml");
    derail::fuzz::write_file(o.config, config_text);
  }
  derail::fuzz::write_file(o.input, text);

  // What the reader makes of the log, with the replay's options.
  candump::ReadOptions ro;
  ro.skip_non_frame_lines = skip_non_frame;
  const auto max_gap_ns = static_cast<std::int64_t>(max_gap_s * 1e9 + 0.5);
  set_read_options(ro, accept_steps, max_gap_ns);
  const candump::LoadedLog log = candump::parse_log(text, ro);
  check_clock_rule(log, ro, max_gap_ns);
  // Known finding (README.md): a log reaching the largest time a line can hold overflows the
  // replay's tick clock (last + one tick). Such logs are not replayed when skipping known findings.
  if (derail::fuzz::skip_known_findings()) {
    for (const candump::LoggedFrame& f : log.frames)
      if (f.time_ns > std::numeric_limits<std::int64_t>::max() - 3600 * kSecond) return 0;
  }
  const std::int64_t bound = span_bound(text, has_gap_rule ? max_gap_ns : std::numeric_limits<std::int64_t>::max());
  if (bound > kMaxSpan) return 0;  // too long in virtual time for a fuzz execution

  const RunResult r = run(o);
  FUZZ_CHECK_MSG(r.rc == 0 || r.rc == 1 || r.rc == 2, "exit %d", r.rc);
  if (r.rc == 0) {
    // Notices only (a clock step taken, a gap shortened), each naming its line.
    FUZZ_CHECK_MSG(r.err.empty() || r.err.find("line ") != std::string::npos, "exit 0 with: %s", r.err.c_str());
  } else {
    FUZZ_CHECK_MSG(!r.err.empty(), "exit %d without a message", r.rc);
  }
  if (r.rc == 2 && config_choice == 3) return 0;  // a fuzzed configuration (or the map it names) refused
  FUZZ_CHECK_MSG(r.rc != 2 || o.config.empty() || r.err.find(o.config) == std::string::npos,
                 "a valid configuration refused: %s", r.err.c_str());
  if (!log.ok() || log.frames.empty()) {
    FUZZ_CHECK_MSG(r.rc == 2, "a log the reader refuses (%s) replayed with exit %d", log.first_error().c_str(), r.rc);
    if (!log.line_errors.empty()) {
      const std::string where = "line " + std::to_string(log.line_errors.front().line);
      FUZZ_CHECK_MSG(r.err.find(where) != std::string::npos, "the message does not name %s: %s", where.c_str(),
                     r.err.c_str());
    }
    return 0;
  }
  FUZZ_CHECK_MSG(r.rc == 0, "a log the reader takes refused (exit %d): %s", r.rc, r.err.c_str());
  if (with_output) {
    FUZZ_CHECK(r.out_exists);
    const candump::LoadedLog out = candump::parse_log(r.out);
    FUZZ_CHECK_MSG(out.ok(), "the output is not a clean candump log: %s", out.first_error().c_str());
    FUZZ_CHECK(!out.frames.empty());
    const std::int64_t t0 = log.frames.front().time_ns;
    std::int64_t last = std::numeric_limits<std::int64_t>::min();
    for (const auto& f : log.frames) last = std::max(last, f.time_ns);
    std::map<std::uint32_t, int> counters;
    std::int64_t prev = t0 - t0 % 1000;  // the output log is written in microseconds
    for (const candump::LoggedFrame& f : out.frames) {
      FUZZ_CHECK(f.kind == candump::FrameKind::data && !f.fd && !f.extended && f.len == 8);
      const can::MessageDescriptor* m = can::find_message(f.id);
      FUZZ_CHECK_MSG(m != nullptr && !can::is_input_message(f.id), "output id 0x%X", static_cast<unsigned>(f.id));
      can::CanFrame cf;
      cf.id = f.id;
      cf.dlc = 8;
      std::copy_n(f.data.begin(), 8, cf.data.begin());
      FUZZ_CHECK(cf.data[0] == can::e2e_crc(cf, m->e2e_data_id));
      const int c = cf.data[1] & 0x0F;
      if (const auto it = counters.find(f.id); it != counters.end()) {
        FUZZ_CHECK_MSG(c == (it->second + 1) % 16, "id 0x%X counter %d after %d", static_cast<unsigned>(f.id), c,
                       it->second);
      }
      counters[f.id] = c;
      FUZZ_CHECK(f.time_ns >= prev);
      FUZZ_CHECK_MSG(f.time_ns - kTick <= last, "output at %lld after the last input %lld",  // no overflow at int64 max
                     static_cast<long long>(f.time_ns), static_cast<long long>(last));
      prev = f.time_ns;
    }
  }
  if (twice) {
    const RunResult again = run(o);
    FUZZ_CHECK(again.rc == r.rc && again.out == r.out && again.out_exists == r.out_exists);
  }
  return 0;
}
