#include "derail/linux_port/replay_command.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "derail/candump/log_file.hpp"
#include "derail/files/atomic_file.hpp"
#include "derail/linux_port/monitor_setup.hpp"
#include "derail/linux_port/pair_core.hpp"
#include "derail/log_port/log_port.hpp"
#include "derail/log_port/scan_words.hpp"
#include "derail/log_port/streamed_log.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/wheel_index.hpp"
#include "derail/monitor/monitor_loop.hpp"
#include "derail/vector_log/asc_writer.hpp"
#include "derail/vector_log/log_input.hpp"

namespace derail::linux_port {
namespace {

// The longest gap --max-gap-s may name: a day (the monitor has lost every input after seconds).
constexpr double kMaxGapLimit_s = 86400.0;

// v as printed with `decimals` decimals, without the minus sign of a value that rounds to 0 (an
// unloading of -0.00002, every wheel a little above its static load, reads 0.000, not -0.000).
double shown(double v, int decimals) {
  const double half_unit = 0.5 * std::pow(10.0, -decimals);
  return std::fabs(v) < half_unit ? 0.0 : v;
}

// Text to a stdio stream; the first failed write is remembered (a full disk, a closed pipe).
class TextStream {
 public:
  explicit TextStream(std::FILE* f) : f_(f) {}
  void put(const std::string& s) {
    if (!failed_ && std::fwrite(s.data(), 1, s.size(), f_) != s.size()) fail();
  }
  // Flushes; true when every byte went out.
  bool finish() {
    if (!failed_ && std::fflush(f_) != 0) fail();
    return !failed_;
  }
  const std::string& error() const { return error_; }

 private:
  void fail() {
    failed_ = true;
    error_ = std::strerror(errno);
  }
  std::FILE* f_;
  bool failed_ = false;
  std::string error_;
};

// The track quality class in force as the timeline shows it: its name, or its code when the map
// does not name it; a class the map does not hold says that the envelope is looked up instead.
std::string quality_words(const monitor::TickReport& r) {
  const std::string name = r.quality_name != nullptr ? std::string(r.quality_name) : fmt::format("{}", r.quality);
  return r.quality_not_held ? name + " not held: envelope" : name;
}

// One line: where, how fast, the Y/Q and unloading, the level and its reason, the track quality
// class in force, the driver advisory and which geometry limits it, the prediction for the
// previewed geometry, the criteria exceeded.
std::string timeline_line(double t_s, const monitor::TickReport& r, const char* why) {
  const auto& a = r.alert;
  const std::string pred = r.predicted_valid
                               ? fmt::format("  ahead Y/Q {:.3f} in {:.1f} s", r.predicted_dq, r.time_to_curve_s)
                               : std::string();
  std::string exceeded;
  for (const monitor::Criterion c : monitor::kCriteria) {
    if ((r.criteria.exceeded_bits & monitor::criterion_bit(c)) == 0) continue;
    exceeded += fmt::format("{}{}", exceeded.empty() ? "  exceeded: " : ", ", monitor::label(c));
  }
  return fmt::format(
      "{:8.3f} s {:8.1f} m {:6.1f} km/h  R {:>8}  Y/Q {:6.3f} {:<4} unload {:5.3f}  {:<8} {:<19}  class {:<11}  safe "
      "{:5.1f} km/h ({}){}{}{}\n",
      t_s, r.distance_m, model::mps_to_kmh(r.speed_mps),
      r.curvature_per_m == 0.0 ? std::string("straight") : fmt::format("{:.0f}", 1.0 / r.curvature_per_m),
      shown(r.dq_processed_max, 3), r.dq_wheel >= 0 ? model::wheel_name(r.dq_wheel) : "-", shown(r.unloading_max, 3),
      monitor::to_string(a.level), a.level == monitor::AlertLevel::normal ? "" : monitor::label(a.reason),
      quality_words(r), r.safe_speed_kmh, monitor::label(r.safe_speed_source), pred, exceeded, why);
}

// The output log as it is produced: a temporary beside --out (or nothing without --out); a
// --out ending in .asc gets the candump lines as Vector ASC.
class FileOutput final : public log_port::TextOutput {
 public:
  FileOutput(files::AtomicFile* file, bool asc) : file_(file) {
    if (file != nullptr && asc) asc_ = std::make_unique<vector_log::CandumpToAsc>(put, file);
  }
  bool write(const char* text, std::size_t size) override {
    if (asc_ != nullptr) return asc_->write(std::string_view(text, size));
    return file_ == nullptr || file_->write(std::string_view(text, size));
  }
  // The ASC footer: "" or why it failed.
  std::string finish() { return asc_ == nullptr || asc_->finish() ? "" : asc_->error(); }

 private:
  static bool put(void* file, std::string_view text) { return static_cast<files::AtomicFile*>(file)->write(text); }
  files::AtomicFile* file_;
  std::unique_ptr<vector_log::CandumpToAsc> asc_;
};

// The observer's view of the frames the monitor takes: a receiver between the source and it.
class ObservedSource final : public monitor::FrameSource, private monitor::FrameReceiver {
 public:
  ObservedSource(monitor::FrameSource& source, ReplayObserver& observer) : source_(&source), observer_(&observer) {}
  std::size_t poll(std::int64_t now_ns, std::size_t max_frames, monitor::FrameReceiver& to) override {
    to_ = &to;
    return source_->poll(now_ns, max_frames, *this);
  }
  bool degraded() const override { return source_->degraded(); }

 private:
  void receive(const can::CanFrame& frame, std::int64_t rx_ns) override {
    observer_->input(frame, rx_ns);
    to_->receive(frame, rx_ns);
  }
  void receive(const monitor::InputSample& sample, std::int64_t rx_ns) override { to_->receive(sample, rx_ns); }
  void receive(const monitor::ChannelCheck& record, std::int64_t rx_ns) override { to_->receive(record, rx_ns); }
  monitor::FrameSource* source_;
  ReplayObserver* observer_;
  monitor::FrameReceiver* to_ = nullptr;
};

// The observer's view of the output: the loop's second sink.
class ObservedSink final : public monitor::FrameSink {
 public:
  explicit ObservedSink(ReplayObserver& observer) : observer_(&observer) {}
  void send(const monitor::TickFrames& frames, const monitor::TickContext& tick) override {
    for (int i = 0; i < frames.count; ++i) observer_->output(frames.frame[static_cast<unsigned>(i)], tick.time_ns);
  }

 private:
  ReplayObserver* observer_;
};

candump::ReadOptions read_options(const ReplayOptions& o) {
  candump::ReadOptions read;
  read.skip_non_frame_lines = o.skip_non_frame_lines;
  read.accept_clock_steps = o.accept_clock_steps;
  read.max_gap_ns = static_cast<std::int64_t>(std::llround(o.max_gap_s * 1e9));
  return read;
}

// The first pass: the span, the interface, the first bad line; nothing kept but those. False
// after saying why on err.
bool scan_input(const ReplayOptions& o, vector_log::LogInput& log, std::span<char> buffer,
                const candump::ReadOptions& read, log_port::LogScan& scan, std::FILE* err) {
  scan = log_port::scan_log(log, buffer.data(), buffer.size(), read);
  if (!scan.ok()) {
    // An ASC or BLF file's own fault comes in its terms ("line 12: ...", "byte 4096: ...").
    const bool own = scan.status == log_port::LogScan::Status::read_error && !log.error().empty();
    fmt::print(err, "derail replay: {}: {}{}\n", o.input, own ? log.error() : log_port::scan_error_words(scan),
               scan.error == candump::LineError::not_a_frame
                   ? "; --skip-non-frame-lines skips and counts lines that are not frames"
                   : "");
    return false;
  }
  if (const std::string note = log_port::clock_adjustment_words(scan.clock, read.max_gap_ns); !note.empty()) {
    fmt::print(err, "derail replay: {}: {}\n", o.input, note);
  }
  return true;
}

// The output goes where --out names, as it is produced; never onto this run's own inputs. False
// after saying why on err; without --out, `file` stays empty.
bool create_output(const ReplayOptions& o, std::unique_ptr<files::AtomicFile>& file, std::FILE* err) {
  if (o.output.empty()) return true;
  files::AtomicFile::OpenResult created = files::AtomicFile::create(o.output, {o.input, o.config, o.map});
  if (!created.ok()) {
    fmt::print(err, "derail replay: --out {}\n", created.error);
    return false;
  }
  file = std::move(created.file);
  return true;
}

// Runs the loop to its end, a timeline line every timeline_every_s and at each change of level
// or of the track quality class in force (so that the tick of the switch shows).
void run_with_timeline(monitor::MonitorLoop& loop, const ReplayOptions& o, std::int64_t t0, TextStream& timeline) {
  monitor::AlertLevel last_level = monitor::AlertLevel::normal;
  monitor::TrackQualityCode last_quality = 0;
  bool last_not_held = false, first = true;
  double last_line_s = -1e9;
  while (loop.step()) {
    const monitor::TickReport& r = loop.report();
    // The loop's time: a paired channel's report carries its tick number's time instead.
    const double t_s = static_cast<double>(loop.timing().now_ns - t0) * 1e-9;
    const bool level_changed = r.alert.level != last_level;
    const bool quality_changed = !first && (r.quality != last_quality || r.quality_not_held != last_not_held);
    if (!o.quiet && (level_changed || quality_changed || t_s - last_line_s >= o.timeline_every_s - 1e-9)) {
      timeline.put(timeline_line(t_s, r,
                                 level_changed && quality_changed ? "  <- level change, class change"
                                 : level_changed                  ? "  <- level change"
                                 : quality_changed                ? "  <- class change"
                                                                  : ""));
      last_line_s = t_s;
    }
    last_level = r.alert.level;
    last_quality = r.quality;
    last_not_held = r.quality_not_held;
    first = false;
  }
}

std::string summary_line(const monitor::MonitorCounters& c, const log_port::StreamedLogSource& source,
                         const log_port::LogScan& scan, const ReplayOptions& o) {
  std::string extra;
  if (source.error_frames() != 0) extra += fmt::format(", {} error frames", source.error_frames());
  if (o.skip_non_frame_lines) extra += fmt::format(", {} non-frame lines skipped", scan.skipped_lines);
  if (c.quality_not_held != 0)
    extra += fmt::format(", {} track quality frames with a class not held", c.quality_not_held);
  return fmt::format(
      "summary: {} ticks, {} frames in ({} rejected, {} not classic CAN), {} frames out ({} alerts), {} model "
      "resets{}\n",
      c.ticks, c.inputs_received, c.inputs_rejected, source.unusable(), c.frames_sent, c.alerts_sent, c.model_resets,
      extra);
}

// The output log flushed and committed, the timeline flushed: 0, or 1 after saying what failed.
int finish_outputs(const ReplayOptions& o, log_port::LogLineSink& sink, FileOutput& text, files::AtomicFile* out_file,
                   TextStream& timeline, std::FILE* err) {
  if (!sink.flush() || sink.dropped() != 0) {
    fmt::print(err, "derail replay: {} output frames could not be written as candump lines{}\n", sink.dropped(),
               out_file != nullptr ? fmt::format(" to {}", o.output) : "");
    return 1;
  }
  if (const std::string e = text.finish(); !e.empty()) {
    fmt::print(err, "derail replay: --out {}: {}\n", o.output, e);
    return 1;
  }
  if (out_file != nullptr) {
    if (const std::string e = out_file->commit(); !e.empty()) {
      fmt::print(err, "derail replay: --out {}\n", e);
      return 1;
    }
  }
  if (!timeline.finish()) {
    fmt::print(err, "derail replay: cannot write the timeline to standard output: {}\n", timeline.error());
    return 1;
  }
  return 0;
}

}  // namespace

std::string validate(const ReplayOptions& o) {
  if (!std::isfinite(o.timeline_every_s) || o.timeline_every_s <= 0.0) {
    return fmt::format("--timeline-every-s {}: must be finite and > 0", o.timeline_every_s);
  }
  if (!std::isfinite(o.max_gap_s) || o.max_gap_s < 1.0 || o.max_gap_s > kMaxGapLimit_s) {
    return fmt::format("--max-gap-s {}: must be in [1, {:g}] s", o.max_gap_s, kMaxGapLimit_s);
  }
  if (!o.channel.empty() && o.channel != "a" && o.channel != "b")
    return fmt::format("--channel {}: must be a (the master) or b (the checker)", o.channel);
  return "";
}

int run_monitor_replay_command(const ReplayOptions& o, std::FILE* out, std::FILE* err, ReplayObserver* observer) {
  if (const std::string e = validate(o); !e.empty()) {
    fmt::print(err, "derail replay: {}\n", e);
    return 2;
  }
  MonitorSetupResult s = set_up_monitor(o.config, o.map);
  if (!s.ok) {
    fmt::print(err, "derail replay: {}\n", s.error);
    return 2;
  }
  const MonitorSetup& setup = s.setup;
  // A candump, ASC or BLF log by its extension, read as candump text (vector_log/log_input.hpp).
  vector_log::OpenedLog opened = vector_log::open_log(o.input);
  if (!opened.ok()) {
    fmt::print(err, "derail replay: {}: {}\n", o.input, opened.error);
    return 2;
  }
  vector_log::LogInput& log = *opened.log;
  const candump::ReadOptions read = read_options(o);
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): the reads fill it
  std::array<char, std::size_t{64} * 1024> read_buffer;
  log_port::LogScan scan;
  if (!scan_input(o, log, read_buffer, read, scan, err)) return 2;
  std::unique_ptr<files::AtomicFile> out_file;
  if (!create_output(o, out_file, err)) return 2;
  if (!log.rewind()) {
    fmt::print(err, "derail replay: {}: cannot read it a second time: {}\n", o.input, std::strerror(errno));
    return 2;
  }

  PairCore pair(o.channel.empty() ? setup.config.pair_channel : o.channel, setup.settings, setup.map.get(),
                setup.config.pair);
  log_port::StreamedLogSource source(log, read_buffer.data(), read_buffer.size(), read);
  FileOutput text(out_file.get(), vector_log::log_format_of(o.output) == vector_log::LogFormat::asc);
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): the sink fills it
  std::array<char, std::size_t{16} * 1024> line_buffer;
  log_port::LogLineSink sink(scan.iface, text, line_buffer.data(), line_buffer.size());
  monitor::VirtualTickClock clock(scan.first_ns, scan.last_ns);
  std::unique_ptr<ObservedSource> observed_source;
  std::unique_ptr<ObservedSink> observed_sink;
  monitor::MonitorLoopPorts ports{&source, nullptr, {&sink, nullptr}};
  if (observer != nullptr) {
    observer->begin(scan.first_ns, scan.last_ns);
    observed_source = std::make_unique<ObservedSource>(source, *observer);
    observed_sink = std::make_unique<ObservedSink>(*observer);
    ports.primary = observed_source.get();
    ports.sinks[1] = observed_sink.get();
  }
  monitor::MonitorLoop loop(pair.core(), clock, ports);

  TextStream timeline(out);
  if (!o.quiet) {
    // The file's name only: the timeline is a golden file, the same wherever the log lies.
    timeline.put(fmt::format("derail replay {}: {} frames over {:.3f} s, vehicle {}, prediction {}\n",
                             std::filesystem::path(o.input).filename().string(), scan.frames,
                             static_cast<double>(scan.last_ns - scan.first_ns) * 1e-9, setup.config.vehicle,
                             setup.map ? "on" : "off"));
    if (pair.paired() != nullptr) timeline.put(fmt::format("as {} of a pair\n", channel_words(pair.paired()->role())));
  }
  run_with_timeline(loop, o, scan.first_ns, timeline);
  if (source.failed()) {
    // The second pass met a line the first did not: the file changed under the replay.
    fmt::print(err, "derail replay: {}: the log changed while it was replayed (after {} of its {} frames)\n", o.input,
               source.frames_read(), scan.frames);
    return 2;
  }
  if (!o.quiet) {
    timeline.put(summary_line(pair.core().counters(), source, scan, o));
    if (pair.paired() != nullptr) timeline.put(pair_summary(*pair.paired()));
  }
  return finish_outputs(o, sink, text, out_file.get(), timeline, err);
}

}  // namespace derail::linux_port
