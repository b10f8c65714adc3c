#include "derail/linux_port/replay_command.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "derail/candump/log_reader.hpp"
#include "derail/files/atomic_file.hpp"
#include "derail/linux_port/candump_port.hpp"
#include "derail/monitor/monitor_loop.hpp"
#include "derail/linux_port/monitor_setup.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::linux_port {
namespace {

// v as printed with `decimals` decimals, without the minus sign of a value that rounds to 0 (an
// unloading of -0.00002, every wheel a little above its static load, reads 0.000, not -0.000).
double shown(double v, int decimals) {
  const double half_unit = 0.5 * std::pow(10.0, -decimals);
  return std::fabs(v) < half_unit ? 0.0 : v;
}

// One line: where, how fast, the Y/Q and unloading, the level and its reason, the driver advisory
// and which geometry limits it, the prediction for the previewed geometry, the criteria exceeded.
void print_timeline_line(std::FILE* out, double t_s, const monitor::TickReport& r, const char* why) {
  const auto& a = r.alert;
  const std::string pred =
      r.predicted_valid ? fmt::format("  ahead Y/Q {:.3f} in {:.1f} s", r.predicted_dq, r.time_to_curve_s) : std::string();
  std::string exceeded;
  for (const monitor::Criterion c : monitor::kCriteria) {
    if ((r.criteria.exceeded_bits & monitor::criterion_bit(c)) == 0) continue;
    exceeded += fmt::format("{}{}", exceeded.empty() ? "  exceeded: " : ", ", can::label(c));
  }
  fmt::print(out, "{:8.3f} s {:8.1f} m {:6.1f} km/h  R {:>8}  Y/Q {:6.3f} {:<4} unload {:5.3f}  {:<8} {:<19}  safe {:5.1f} km/h ({}){}{}{}\n",
             t_s, r.distance_m, model::mps_to_kmh(r.speed_mps),
             r.curvature_per_m == 0.0 ? std::string("straight") : fmt::format("{:.0f}", 1.0 / r.curvature_per_m),
             shown(r.dq_processed_max, 3), r.dq_wheel >= 0 ? model::wheel_name(r.dq_wheel) : "-", shown(r.unloading_max, 3),
             can::to_string(a.level), a.level == monitor::AlertLevel::normal ? "" : can::label(a.reason),
             r.safe_speed_kmh, can::label(r.safe_speed_source), pred, exceeded, why);
}

}  // namespace

int run_replay_command(const ReplayOptions& o, std::FILE* out, std::FILE* err, ReplayFrames* frames) {
  MonitorSetupResult s = set_up_monitor(o.config, o.map);
  if (!s.ok) {
    fmt::print(err, "derail replay: {}\n", s.error);
    return 2;
  }
  const MonitorSetup& setup = s.setup;
  candump::ReadOptions read;
  read.skip_non_frame_lines = o.skip_non_frame_lines;
  const candump::LoadedLog log = candump::load_log(o.input, read);
  if (!log.ok()) {
    const bool non_frame = !log.line_errors.empty() && log.io_error.empty() &&
                           log.line_errors.front().error == candump::LineError::not_a_frame;
    fmt::print(err, "derail replay: {}: {}{}{}\n", o.input, log.first_error(),
               log.line_errors.size() > 1 ? fmt::format(" ({} bad lines in all)", log.line_errors.size()) : "",
               non_frame ? "; --skip-non-frame-lines skips and counts lines that are not frames" : "");
    return 2;
  }
  if (log.frames.empty()) {
    fmt::print(err, "derail replay: {}: no frames\n", o.input);
    return 2;
  }
  monitor::Monitor m(setup.settings, setup.map.get());
  const std::int64_t t0 = log.frames.front().time_ns;
  const std::int64_t t_end = log.frames.back().time_ns;
  CandumpSource source(log.frames);
  // About five output frames a tick, one a line of ~46 characters.
  StringOutput text(static_cast<std::size_t>((t_end - t0) / monitor::Monitor::kTick_ns + 2) * 5 * 48);
  std::array<char, 16 * 1024> line_buffer;
  log_port::LogLineSink sink(log.frames.front().iface, text, line_buffer.data(), line_buffer.size());
  monitor::VirtualTickClock clock(t0, t_end);
  monitor::MonitorLoop loop(m, clock, monitor::MonitorLoopPorts{&source, nullptr, {&sink, nullptr}});

  if (!o.quiet) {
    // The file's name only: the timeline is a golden file, the same wherever the log lies.
    fmt::print(out, "derail replay {}: {} frames over {:.3f} s, vehicle {}, prediction {}\n",
               std::filesystem::path(o.input).filename().string(), log.frames.size(),
               static_cast<double>(t_end - t0) * 1e-9, setup.config.vehicle, setup.map ? "on" : "off");
  }
  monitor::AlertLevel last_level = monitor::AlertLevel::normal;
  double last_line_s = -1e9;
  while (loop.step()) {
    const monitor::TickReport& r = loop.report();
    const double t_s = static_cast<double>(r.time_ns - t0) * 1e-9;
    if (!o.quiet && (r.alert.level != last_level || t_s - last_line_s >= o.timeline_every_s - 1e-9)) {
      print_timeline_line(out, t_s, r, r.alert.level != last_level ? "  <- level change" : "");
      last_line_s = t_s;
    }
    last_level = r.alert.level;
  }
  const monitor::MonitorCounters& c = m.counters();
  if (!o.quiet) {
    fmt::print(out, "summary: {} ticks, {} frames in ({} rejected, {} not classic CAN), {} frames out ({} alerts), {} model resets{}\n",
               c.ticks, c.frames_received, c.frames_rejected, source.unusable(), c.frames_sent, c.alerts_sent, c.model_resets,
               o.skip_non_frame_lines ? fmt::format(", {} non-frame lines skipped", log.skipped_lines) : "");
  }
  if (!sink.flush() || sink.dropped() != 0) {
    fmt::print(err, "derail replay: {} output frames could not be written as candump lines\n", sink.dropped());
    return 1;
  }
  if (!o.output.empty()) {
    if (const std::string e = files::write_file_atomically(o.output, text.text()); !e.empty()) {
      fmt::print(err, "derail replay: --out {}\n", e);
      return 1;
    }
  }
  if (frames != nullptr) {
    frames->input = log.frames;
    frames->output = candump::parse_log(text.text()).frames;  // the log as written, read back
  }
  return 0;
}

}  // namespace derail::linux_port
