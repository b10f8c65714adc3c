// `derail replay`: option parsing only; the plot (--plot, with the offline tools) is drawn by the
// tools from the replay's input and output frames.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "derail/cli/cli_checks.hpp"
#include "derail/linux_port/replay_command.hpp"
#ifdef DERAIL_OFFLINE_TOOLS
#include "derail/tools/monitor_run_plot.hpp"
#endif

namespace derail::cli {

using namespace linux_port;  // the options struct and run function this file parses for

void add_replay_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* c = app.add_subcommand("replay", "Run the monitor in virtual time over a candump log of input frames");
  c->add_option("input", o->input, "Input candump log (any interface name)")->required();
  c->add_option("--out", o->output, "Write every output frame to this candump log (virtual timestamps)");
  c->add_option("--config", o->config, "Monitor configuration (TOML)");
  c->add_option("--map", o->map,
                "Curving map file for the prediction (default: the configuration's, or the built-in one)");
  c->add_option("--timeline-every-s", o->timeline_every_s, "Timeline line interval, s")
      ->capture_default_str()
      ->check(finite_positive(1e6));
  c->add_option("--channel", o->channel,
                "Replay as one channel of a two-channel pair: a (the master) or b (the checker, on the master's "
                "records in the log); default: the configuration's [pair] channel, else alone")
      ->check(CLI::IsMember({"a", "b"}));
  c->add_flag("--quiet", o->quiet, "No timeline");
  c->add_flag("--skip-non-frame-lines", o->skip_non_frame_lines,
              "Skip log lines that are not frames (counted in the summary) instead of failing on the first");
  c->add_flag("--accept-clock-steps", o->accept_clock_steps,
              "Take a timestamp earlier than the previous frame's as a clock step (the log's times from there on move "
              "later by the step) instead of an error naming the line");
  c->add_option(
       "--max-gap-s", o->max_gap_s,
       "A gap between two frames longer than this is shortened to it (reported; the times after it move earlier)")
      ->capture_default_str()
      ->check(finite_in(1.0, 86400.0));
#ifdef DERAIL_OFFLINE_TOOLS
  auto plot = std::make_shared<std::string>();
  c->add_option(
      "--plot", *plot,
      "Draw the run against distance (FILE.png or FILE.svg, gnuplot): Y/Q, unloading, Sum Y, speed and safe speed, "
      "curvature and cant, alert levels");
  c->callback([o, plot, &exit_status] {
    // The picture's series as the replay goes, decimated: nothing of the run is kept but that.
    struct PlotObserver final : ReplayObserver {
      std::optional<tools::MonitorRunSeriesBuilder> series;
      void begin(std::int64_t first_ns, std::int64_t last_ns) override { series.emplace(first_ns, last_ns); }
      void input(const can::CanFrame& f, std::int64_t t_ns) override { series->input(f, t_ns); }
      void output(const can::CanFrame& f, std::int64_t t_ns) override { series->output(f, t_ns); }
    } observer;
    exit_status = run_monitor_replay_command(*o, stdout, stderr, plot->empty() ? nullptr : &observer);
    if (exit_status != 0 || plot->empty()) return;
    const std::string title = fmt::format("derail replay {}", std::filesystem::path(o->input).filename().string());
    if (const tools::PlotResult p = tools::plot_monitor_run(*plot, observer.series->finish(), title); !p.ok) {
      fmt::print(stderr, "derail replay: {}\n", p.message);
      exit_status = 1;
    }
  });
#else
  c->callback([o, &exit_status] { exit_status = run_monitor_replay_command(*o, stdout, stderr, nullptr); });
#endif
}

}  // namespace derail::cli
