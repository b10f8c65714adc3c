// `derail sweep`, `derail critical-speed`, `derail report`: option parsing only.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "derail/cli/cli_checks.hpp"
#include "derail/files/output_file.hpp"
#include "derail/tools/critical_speed_table.hpp"
#include "derail/tools/progress.hpp"
#include "derail/tools/report_command.hpp"
#include "derail/tools/sweep_command.hpp"

namespace derail::cli {

using namespace tools;  // the options structs and run functions this file parses for

namespace {

// The ranges of the analysis options: physically meaningful, and each run's time bounded.
constexpr double kMaxSpeed_kmh = 700.0;      // as simulate's --speed-kmh
constexpr double kMinSpeedStep_kmh = 0.1;    // with at most 1001 speeds a sweep (sweep_command.cpp)
constexpr double kMinReportStep_kmh = 1.0;   // the report's figures: 150 ... 600 km/h, at most 451 speeds each
constexpr double kMaxRadius_m = 1e6;         // beyond 1000 km a curve is straight track
constexpr double kMaxCant_mm = 200.0;        // as simulate's --cant-mm
constexpr double kMaxRun_s = 3600.0;         // --settle-s, --window-s: as simulate's --seconds
constexpr double kTick_s = 0.005;            // the model's step: the shortest statistics window
constexpr double kMinResolution_kmh = 0.01;  // a bisection ends: 0.01 km/h is finer than any use of the result

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<SweepOptions>();
  auto vary = std::make_shared<std::string>();
  auto figure = std::make_shared<int>(0);
  CLI::App* c = app.add_subcommand("sweep", "Y/Q against speed for suspension variants and creep laws");
  c->add_option("--from", o->plan.from_kmh, "First speed, km/h")
      ->capture_default_str()
      ->check(finite_in(0.0, kMaxSpeed_kmh));
  c->add_option("--to", o->plan.to_kmh, "Last speed, km/h")
      ->capture_default_str()
      ->check(finite_in(0.0, kMaxSpeed_kmh));
  c->add_option("--step", o->plan.step_kmh, "Speed step, km/h (at most 1001 speeds from --from to --to)")
      ->capture_default_str()
      ->check(finite_in(kMinSpeedStep_kmh, kMaxSpeed_kmh));
  c->add_option("--radius-m", o->track.radius_m, "Curve radius, m (> 0 left, < 0 right, 0 straight)")
      ->capture_default_str()
      ->check(finite_in(-kMaxRadius_m, kMaxRadius_m));
  c->add_option("--cant-mm", o->track.cant_mm, "Cant, mm")->capture_default_str()->check(finite_in(0.0, kMaxCant_mm));
  c->add_option("--vary", *vary, "Varied parameter: Kpz, Kpy, Csz or Csy (soft and hard)");
  c->add_option("--creep", o->plan.creep, "linear, heuristic or both")->capture_default_str();
  c->add_option("--vehicle", o->vehicle.vehicle, "default, manchester or FILE.toml")->capture_default_str();
  c->add_option("--contact", o->vehicle.contact,
                "Wheel-rail contact: profile or conical; default the vehicle's (built-in: profile)");
  c->add_option("--irregularity", o->irregularity.name, "Track irregularity: german-low, german-high or FILE.csv");
  c->add_option("--seed", o->irregularity.seed, "Seed of the generated irregularity")->capture_default_str();
  c->add_option("--settle-s", o->track.settle_s, "Run this long before the window, s")
      ->capture_default_str()
      ->check(finite_positive(kMaxRun_s));
  c->add_option("--window-s", o->track.window_s, "Statistics window, s (at least a tick, 0.005 s)")
      ->capture_default_str()
      ->check(finite_in(kTick_s, kMaxRun_s));
  c->add_option("--threads", o->threads, "Worker threads (0: all cores)")->capture_default_str()->check(thread_count());
  c->add_option("--csv", o->csv,
                "Write the results as CSV to FILE, or - for standard output (the table then goes to standard error)");
  c->add_option("--plot", o->plot, "Write a plot, FILE.svg or FILE.png (gnuplot)");
  CLI::Option* fig = c->add_option("--figure", *figure, "Reproduce the set-up of the paper's figure 5, 6, 7, 8 or 9");
  auto quiet = std::make_shared<bool>(false);
  c->add_flag("--quiet", *quiet, "No progress on standard error (shown only on a terminal)");
  c->callback([o, vary, figure, fig, quiet, &exit_status] {
    o->progress = !*quiet;
    if (!vary->empty()) {
      o->plan.vary = model::parse_varied_parameter(*vary);
      if (!o->plan.vary)
        return usage_error(exit_status, "sweep", fmt::format("--vary '{}': expected Kpz, Kpy, Csz or Csy", *vary));
    }
    if (fig->count() > 0) o->figure = *figure;
    exit_status = run_sweep_command(*o, stdout, stderr);
  });
}

void add_critical_speed_command(CLI::App& app, int& exit_status) {
  auto vehicle = std::make_shared<vehicle_data::VehicleChoice>();
  auto search = std::make_shared<CriticalSpeedSearch>();
  auto csv = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  CLI::App* c = app.add_subcommand("critical-speed", "Linear and non-linear critical hunting speeds, all variants");
  c->add_option("--vehicle", vehicle->vehicle, "default, manchester or FILE.toml")->capture_default_str();
  c->add_option("--contact", vehicle->contact,
                "Wheel-rail contact: profile or conical; default the vehicle's (built-in: profile)");
  c->add_option("--from", search->from_kmh, "Lowest speed searched, km/h")
      ->capture_default_str()
      ->check(finite_positive(kMaxSpeed_kmh));
  c->add_option("--to", search->to_kmh, "Highest speed searched, km/h")
      ->capture_default_str()
      ->check(finite_positive(kMaxSpeed_kmh));
  c->add_option("--resolution", search->resolution_kmh, "Bisection resolution, km/h")
      ->capture_default_str()
      ->check(finite_in(kMinResolution_kmh, 100.0));
  c->add_option("--threads", *threads, "Worker threads (0: all cores)")->capture_default_str()->check(thread_count());
  c->add_option(
      "--csv", *csv,
      "Write the table as CSV to FILE, or - for standard output (the text table then goes to standard error)");
  auto quiet = std::make_shared<bool>(false);
  c->add_flag("--quiet", *quiet, "No progress on standard error (shown only on a terminal)");
  c->callback([vehicle, search, csv, threads, quiet, &exit_status] {
    const vehicle_data::VehicleChoiceResult v = vehicle_data::resolve_vehicle(*vehicle);
    if (!v.ok) return usage_error(exit_status, "critical-speed", v.error);
    if (!(search->from_kmh > 0.0) || !(search->to_kmh > search->from_kmh) || !(search->resolution_kmh > 0.0))
      return usage_error(exit_status, "critical-speed", "need 0 < --from < --to and --resolution > 0");
    std::vector<CriticalSpeedRow> rows;
    {
      ProgressReporter progress(stderr, "derail critical-speed", kCriticalSpeedJobs, progress_wanted(stderr, *quiet));
      rows = critical_speed_table(v.params, *search, *threads, v.contact_table, [&] { progress.step(); });
    }
    // With --csv - standard output carries the CSV alone; the table goes to standard error.
    if (*csv == "-") {
      fmt::print(stderr, "{}", critical_speed_text(rows, *search));
    } else if (const std::string e = files::write_output("-", critical_speed_text(rows, *search), stdout); !e.empty()) {
      fmt::print(stderr, "derail critical-speed: {}\n", e);
      exit_status = 1;
      return;
    }
    exit_status = 0;
    if (!csv->empty()) {
      if (const std::string e = files::write_output(*csv, critical_speed_csv(rows), stdout); !e.empty()) {
        fmt::print(stderr, "derail critical-speed: --csv {}\n", e);
        exit_status = 1;
      }
    }
  });
}

void add_report_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* c = app.add_subcommand("report", "Paper figures, critical speeds and a Markdown summary into a folder");
  c->add_option("--out", o->out_dir, "Output folder")->required();
  c->add_option("--vehicle", o->vehicle.vehicle, "default, manchester or FILE.toml")->capture_default_str();
  c->add_option("--step", o->step_kmh, "Speed step of the figure sweeps (150 ... 600 km/h), km/h")
      ->capture_default_str()
      ->check(finite_in(kMinReportStep_kmh, 450.0));
  c->add_option("--threads", o->threads, "Worker threads (0: all cores)")->capture_default_str()->check(thread_count());
  c->add_flag("--quiet", o->quiet, "No progress on standard error (shown only on a terminal)");
  c->callback([o, &exit_status] { exit_status = run_report_command(*o, stdout, stderr); });
}

}  // namespace derail::cli
