// derail-m7: the whole monitor on a Cortex-M7, replaying a candump log in virtual time through
// semihosting exactly as `derail replay INPUT --out OUTPUT` does on Linux (the same core, loop
// body, log port rules, line parser and formatter), measuring the executed instructions of every
// tick. Run by scripts/m7-replay.sh under
//   qemu-system-arm -M mps2-an500 -nographic -semihosting -icount shift=0 -kernel derail-m7.elf
//     -append "in=IN out=OUT [settings=FILE] [map=FILE] [ticks=FILE] [channel=a|b]"
//   in=       the input candump log (read twice: a scan for its span and its errors, then the run)
//   out=      the output candump log (written a buffer at a time)
//   settings= a settings block (`derail config export`); without it the built-in configuration
//   map=      a curving map file (`derail map build`); without it the built-in vehicle's map
//   ticks=    per tick, four little-endian u32 counts of the instruction counter (40 instructions
//             each; instruction_counter.hpp): the whole loop step, the frame source's poll, the
//             monitor's receive (decode and E2E) inside the poll, the sink's send
//   channel=  derail-m7-pair only (DERAIL_M7_PAIR): a or b, one channel of a two-channel pair
//             (docs/safety.md), as `derail replay --channel`: a (the master) sends the outputs and
//             its records, b (the checker) runs on
//             the master's records in the log and sends only its own; without it the monitor alone
//   stall=TICK stall_us=US   test image derail-m7-watchdog-stall only (DERAIL_M7_TEST_STALL): tick
//             TICK (from 1) spins US microseconds of virtual time before its kick
// The board's watchdog (mps2_watchdog.hpp) runs from the first tick to the last, kicked once per
// completed tick; a missed deadline is counted by its NMI, reported as MH_Fault 4 and printed.
// It prints one line: what ran, the counts, the stack's high-water mark and the image's layout; a
// pair's channel a second, `derail replay`'s pair line (records, ticks agreed, the verdict).
// Exit status 0; 2 for an input it cannot read or a settings block or map it cannot take (after
// the MonitorHealth frame with the fault, and no tick); 1 when the output could not be written.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "derail/candump/line_parser.hpp"
#include "derail/log_port/log_port.hpp"
#include "derail/log_port/streamed_log.hpp"
#include "derail/m7/instruction_counter.hpp"
#include "derail/m7/monitor_start.hpp"
#include "derail/m7/mps2_watchdog.hpp"
#include "derail/m7/semihosting.hpp"
#include "derail/m7/semihosting_log_port.hpp"
#include "derail/m7/startup.hpp"
#include "derail/m7/text.hpp"
#include "derail/monitor/monitor_loop.hpp"
#include "derail/monitor/output_frames.hpp"
#ifdef DERAIL_M7_PAIR
#include "derail/monitor/paired_can_monitor.hpp"
#endif
#include "derail/monitor/settings_block.hpp"
#include "derail/monitor/tick_clock.hpp"

using namespace derail;

namespace {

// Buffers in static storage (the linker counts them; nothing is allocated).
constexpr std::size_t kReadBuffer = 4096;
constexpr std::size_t kLineBuffer = 4096;
constexpr std::size_t kMaxMapFile = 24 * 1024;      // the standard grid's map is 16 220 bytes
constexpr std::size_t kMaxSettingsFile = 2 * 1024;  // a settings block is under 600 bytes
constexpr std::size_t kTickRecords = 256;
char read_buffer[kReadBuffer];
char line_buffer[kLineBuffer];
std::uint8_t map_file[kMaxMapFile];
std::uint8_t settings_file[kMaxSettingsFile];
std::uint32_t tick_records[kTickRecords][4];
char command_line[512];
m7::MonitorStart monitor_start;

struct Arguments {
  const char* in = nullptr;
  const char* out = nullptr;
  const char* settings = nullptr;
  const char* map = nullptr;
  const char* ticks = nullptr;
  const char* channel = nullptr;  // "a", "b" or none
  std::uint64_t stall_tick = 0;   // test image only
  std::uint64_t stall_us = 0;
};

#ifdef DERAIL_M7_TEST_STALL
bool parse_number(const char* s, std::uint64_t& out) {
  out = 0;
  if (*s == '\0') return false;
  for (; *s != '\0'; ++s) {
    if (*s < '0' || *s > '9') return false;
    out = out * 10 + static_cast<std::uint64_t>(*s - '0');
  }
  return true;
}
#endif

// "program key=value key=value ...": splits in place.
bool parse_arguments(char* line, Arguments& a) {
  char* p = line;
  bool first = true;
  while (*p != '\0') {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    char* token = p;
    while (*p != '\0' && *p != ' ') ++p;
    if (*p == ' ') *p++ = '\0';
    if (first) {  // the program's own name
      first = false;
      continue;
    }
    char* eq = std::strchr(token, '=');
    if (eq == nullptr) return false;
    *eq = '\0';
    const char* value = eq + 1;
    if (std::strcmp(token, "in") == 0)
      a.in = value;
    else if (std::strcmp(token, "out") == 0)
      a.out = value;
    else if (std::strcmp(token, "settings") == 0)
      a.settings = value;
    else if (std::strcmp(token, "map") == 0)
      a.map = value;
    else if (std::strcmp(token, "ticks") == 0)
      a.ticks = value;
#ifdef DERAIL_M7_PAIR
    else if (std::strcmp(token, "channel") == 0 && (std::strcmp(value, "a") == 0 || std::strcmp(value, "b") == 0))
      a.channel = value;
#endif
#ifdef DERAIL_M7_TEST_STALL
    else if (std::strcmp(token, "stall") == 0 && parse_number(value, a.stall_tick))
      continue;
    else if (std::strcmp(token, "stall_us") == 0 && parse_number(value, a.stall_us))
      continue;
#endif
    else
      return false;
  }
  return a.in != nullptr && a.out != nullptr;
}

void say(const m7::Text<512>& t) {
  m7::semihosting::write(t.c_str());
  m7::semihosting::write("\n");
}

// Reads a whole small file (a settings block, a map) into `out`: its size, or -1.
long read_small_file(const char* path, std::uint8_t* out, std::size_t capacity) {
  m7::HostFile f;
  if (!f.open(path, m7::HostFile::Mode::read)) return -1;
  return f.read_all(out, capacity);
}

// The source's poll and the monitor's receive inside it, timed: the tick's cost without the log
// port's own work (text parsing and formatting, which a CAN peripheral does not do).
class TimedReceiver final : public monitor::FrameReceiver {
 public:
  TimedReceiver(const m7::InstructionCounter& c, monitor::FrameReceiver& to) : counter_(&c), to_(&to) {}
  void receive(const can::CanFrame& frame, std::int64_t rx_ns) override {
    const std::uint32_t t0 = counter_->counts();
    to_->receive(frame, rx_ns);
    counts_ += counter_->counts() - t0;
  }
  void receive(const monitor::InputSample& sample, std::int64_t rx_ns) override {
    const std::uint32_t t0 = counter_->counts();
    to_->receive(sample, rx_ns);
    counts_ += counter_->counts() - t0;
  }
  void receive(const monitor::ChannelCheck& record, std::int64_t rx_ns) override {
    const std::uint32_t t0 = counter_->counts();
    to_->receive(record, rx_ns);
    counts_ += counter_->counts() - t0;
  }
  std::uint32_t counts_ = 0;

 private:
  const m7::InstructionCounter* counter_;
  monitor::FrameReceiver* to_;
};

class TimedPort final : public m7::CanPort {
 public:
  TimedPort(const m7::InstructionCounter& c, m7::CanPort& port) : counter_(&c), port_(&port) {}
  std::size_t poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) override {
    TimedReceiver timed(*counter_, to);
    const std::uint32_t t0 = counter_->counts();
    const std::size_t n = port_->poll(now_ns, max_frames, timed);
    poll_counts = counter_->counts() - t0;
    receive_counts = timed.counts_;
    return n;
  }
  bool degraded() const override { return port_->degraded(); }
  void send(const monitor::TickFrames& frames, const monitor::TickContext& tick) override {
    const std::uint32_t t0 = counter_->counts();
    port_->send(frames, tick);
    send_counts = counter_->counts() - t0;
  }
  std::uint64_t dropped() const override { return port_->dropped(); }
  std::uint32_t poll_counts = 0, receive_counts = 0, send_counts = 0;

 private:
  const m7::InstructionCounter* counter_;
  m7::CanPort* port_;
};

// The monitor refuses to start: one MonitorHealth with the fault, stamped at the first tick's time.
int refuse(const m7::MonitorStart& start, const log_port::LogScan& scan, const Arguments& a) {
  m7::Text<512> t;
  t << "derail-m7: " << start.message.view() << " (MH_Fault " << static_cast<std::uint64_t>(start.fault) << " "
    << monitor::label(start.fault) << "; no tick)";
  say(t);
  m7::HostFile out;
  if (!out.open(a.out, m7::HostFile::Mode::write)) return 1;
  log_port::LogLineSink sink(scan.iface, out, line_buffer, sizeof line_buffer);
  sink.write_frame(monitor::start_up_fault_frame(start.fault), scan.first_ns);
  if (!sink.flush() || !out.close()) return 1;
  return 2;
}

// The core the arguments name: a pair's channel in derail-m7-pair, else the monitor alone.
m7::ImageCore image_core([[maybe_unused]] const Arguments& a) {
#ifdef DERAIL_M7_PAIR
  if (a.channel != nullptr) return *a.channel == 'a' ? m7::ImageCore::master : m7::ImageCore::checker;
#endif
  return m7::ImageCore::alone;
}

#ifdef DERAIL_M7_PAIR
// `derail replay`'s pair line (linux_port pair_summary), word for word. Not inlined: its text
// would deepen program_main's frame, which the start-up's map check runs under.
[[gnu::noinline]] void say_pair(const monitor::PairedCanMonitor& p) {
  const monitor::PairVerdict& v = p.verdict();
  const monitor::PairedCanCounters& c = p.pair_counters();
  m7::Text<512> t;
  t << "derail-m7: pair: " << (p.role() == monitor::PairRole::master ? "channel a (master)" : "channel b (checker)")
    << ": " << c.records_received << " records received, " << c.records_sent << " sent, " << v.agreed_ticks
    << " ticks agreed, ";
  if (v.failed())
    t << "FAILED: " << monitor::to_string(v.cause) << " at tick " << static_cast<std::uint64_t>(v.tick);
  else
    t << "agree";
  t << "; " << p.assembler().counters().records_refused << " records refused, " << c.not_inputs << " frames not inputs";
  say(t);
}

#endif

#ifdef DERAIL_M7_TEST_STALL
// Test image only: the tick spins past its deadline (in virtual time: 25 counts a microsecond).
void stall_if_asked(const Arguments& a, std::uint64_t tick, const m7::InstructionCounter& counter) {
  if (tick != a.stall_tick || a.stall_us == 0) return;
  const std::uint32_t t0 = counter.counts();
  while (counter.counts() - t0 < static_cast<std::uint32_t>(a.stall_us * 25)) {}
}
#endif

}  // namespace

// The watchdog's first stage; any other NMI is a fault.
extern "C" void NMI_Handler() {
  if (!m7::mps2_watchdog::on_timeout()) Fault_Handler();
}

extern "C" int program_main() {
  const m7::InstructionCounter counter;
  const std::uint32_t t_start = counter.counts();
  m7::Text<512> t;
  Arguments a;
  if (!m7::semihosting::command_line(command_line, sizeof command_line) || !parse_arguments(command_line, a)) {
    m7::semihosting::write(
        "derail-m7: usage: -append \"in=INPUT.log out=OUTPUT.log [settings=FILE] [map=FILE] [ticks=FILE] "
        "[channel=a|b]\"\n");
    return 2;
  }

  // The input first: its span sets the virtual clock, its first interface the output's.
  // The log's clock follows the host's default rule (frame_stream.hpp): the same frames, the same times.
  const candump::ReadOptions read_options;
  log_port::LogScan scan;
  {
    m7::HostFile in;
    if (!in.open(a.in, m7::HostFile::Mode::read)) {
      t << "derail-m7: " << a.in << ": cannot be opened";
      say(t);
      return 2;
    }
    scan = log_port::scan_log(in, read_buffer, sizeof read_buffer, read_options);
  }
  if (!scan.ok()) {
    // The message `derail replay` gives for the same log, after the file's name.
    t << "derail-m7: " << a.in << ": ";
    switch (scan.status) {
      case log_port::LogScan::Status::read_error:
        t << "read error after line " << static_cast<std::uint64_t>(scan.line);
        break;
      case log_port::LogScan::Status::line_error:
        t << "line " << static_cast<std::uint64_t>(scan.line) << ": " << candump::to_string(scan.error);
        break;
      case log_port::LogScan::Status::no_frames: t << "no frames"; break;
      case log_port::LogScan::Status::ok: break;
    }
    say(t);
    return 2;
  }

  // Settings and map: the files given, or the built-in ones.
  long settings_size = 0, map_size = 0;
  if (a.settings != nullptr && (settings_size = read_small_file(a.settings, settings_file, sizeof settings_file)) < 0) {
    t << "derail-m7: settings " << a.settings << ": cannot be read (or larger than "
      << static_cast<std::uint64_t>(sizeof settings_file) << " bytes)";
    say(t);
    return 2;
  }
  if (a.map != nullptr && (map_size = read_small_file(a.map, map_file, sizeof map_file)) < 0) {
    t << "derail-m7: map " << a.map << ": cannot be read (or larger than "
      << static_cast<std::uint64_t>(sizeof map_file) << " bytes)";
    say(t);
    return 2;
  }
  m7::start_monitor(a.settings != nullptr ? settings_file : nullptr, static_cast<std::size_t>(settings_size),
                    a.settings, a.map != nullptr ? map_file : nullptr, static_cast<std::size_t>(map_size), a.map,
                    monitor_start, image_core(a));
  if (monitor_start.core == nullptr) return refuse(monitor_start, scan, a);

  // The run: the log streamed again, in virtual time.
  m7::HostFile in, out, ticks;
  if (!in.open(a.in, m7::HostFile::Mode::read) || !out.open(a.out, m7::HostFile::Mode::write) ||
      (a.ticks != nullptr && !ticks.open(a.ticks, m7::HostFile::Mode::write))) {
    t << "derail-m7: cannot open " << a.in << ", " << a.out << (a.ticks != nullptr ? " or the ticks file" : "");
    say(t);
    return 2;
  }
  log_port::StreamedLogSource source(in, read_buffer, sizeof read_buffer, read_options);
  log_port::LogLineSink sink(scan.iface, out, line_buffer, sizeof line_buffer);
  m7::LogCanPort log_port(source, sink);
  TimedPort port(counter, log_port);
  monitor::VirtualTickClock clock(scan.first_ns, scan.last_ns);
  monitor::MonitorLoop loop(*monitor_start.core, clock, monitor::MonitorLoopPorts{&port, nullptr, {&port, nullptr}});
  loop.watch_deadlines(&m7::mps2_watchdog::missed_deadlines());
  const std::uint32_t t_ticks = counter.counts();

  std::size_t records = 0;
  bool ticks_ok = true;
  std::uint64_t step_counts_total = 0;
  m7::mps2_watchdog::start();
  for (;;) {
    const std::uint32_t t0 = counter.counts();
    if (!loop.step()) break;
#ifdef DERAIL_M7_TEST_STALL
    stall_if_asked(a, monitor_start.core->counters().ticks, counter);
#endif
    m7::mps2_watchdog::kick();
    const std::uint32_t step = counter.counts() - t0;
    step_counts_total += step;
    if (a.ticks != nullptr) {
      tick_records[records][0] = step;
      tick_records[records][1] = port.poll_counts;
      tick_records[records][2] = port.receive_counts;
      tick_records[records][3] = port.send_counts;
      if (++records == kTickRecords) {
        ticks_ok = ticks.write(reinterpret_cast<const char*>(tick_records), sizeof tick_records) && ticks_ok;
        records = 0;
      }
    }
  }
  m7::mps2_watchdog::stop();
  if (records > 0)
    ticks_ok = ticks.write(reinterpret_cast<const char*>(tick_records), records * sizeof tick_records[0]) && ticks_ok;
  const bool written = sink.flush() && out.close() && sink.dropped() == 0;
  const std::uint32_t t_end = counter.counts();

  const monitor::MonitorCounters& c = monitor_start.core->counters();
  const m7::ImageLayout layout = m7::image_layout();
  t << "derail-m7: " << c.ticks << " ticks, " << c.inputs_received << " frames in (" << c.inputs_rejected
    << " rejected, " << source.unusable() << " not classic CAN), " << c.frames_sent << " frames out (" << c.alerts_sent
    << " alerts), " << c.model_resets << " model resets; instructions: start-up "
    << m7::InstructionCounter::instructions(t_start, t_ticks) << ", ticks "
    << step_counts_total * m7::InstructionCounter::kInstructionsPerCount << ", total "
    << m7::InstructionCounter::instructions(t_start, t_end) << "; stack high water "
    << static_cast<std::uint64_t>(m7::stack_high_water_bytes()) << " of "
    << static_cast<std::uint64_t>(layout.stack_bytes) << " bytes; flash "
    << static_cast<std::uint64_t>(layout.flash_bytes) << ", data " << static_cast<std::uint64_t>(layout.data_bytes)
    << ", bss " << static_cast<std::uint64_t>(layout.bss_bytes) << "; " << monitor_start.message.view();
  say(t);
#ifdef DERAIL_M7_PAIR
  if (monitor_start.paired != nullptr) say_pair(*monitor_start.paired);
#endif
  if (const std::uint32_t missed = m7::mps2_watchdog::missed_deadlines().load(std::memory_order_acquire); missed > 0) {
    t.clear();
    t << "derail-m7: watchdog: " << static_cast<std::uint64_t>(missed)
      << " tick(s) missed the deadline (MH_Fault 4 tick_deadline_missed from then on)";
    say(t);
  }
  if (source.failed()) {
    m7::semihosting::write("derail-m7: the input log could not be read to its end a second time\n");
    return 2;
  }
  if (!written || !ticks_ok) {
    m7::semihosting::write("derail-m7: the output could not be written\n");
    return 1;
  }
  return 0;
}
