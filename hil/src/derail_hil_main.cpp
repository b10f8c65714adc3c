// derail-hil: the HIL harness's command. See hil/README.md.
//   derail-hil run SCENARIO.toml... [--offline] [--derail PATH] [--iface vcan0] [--keep DIR]
//                  [--update-golden] [--regenerate] [--no-golden] [--monitor-config FILE]
//                  [--dds-config FILE] [--report DIR] [--junit FILE.xml] [--quiet]
//   derail-hil generate SCENARIO.toml -o X.in.log
//   derail-hil evaluate SCENARIO.toml --input IN.log --output OUT.log [--live] [--junit FILE.xml]
//   derail-hil replay INPUT.log [--iface vcan0] [--record OUT.log] [--record-all] ...
#include <fmt/format.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "derail/cli/cli_checks.hpp"
#include "derail/files/atomic_file.hpp"
#include "derail/files/output_file.hpp"
#include "derail/hil/expectations.hpp"
#include "derail/hil/input_generator.hpp"
#include "derail/hil/junit_report.hpp"
#include "derail/hil/replay_command.hpp"
#include "derail/hil/scenario_runner.hpp"
#include "derail/hil/scenario_toml.hpp"
#include "derail/hil/verdict_report.hpp"
#include "derail/hil/whole_log.hpp"
#include "derail/socketcan/can_socket.hpp"
#include "derail/tools/monitor_run_plot.hpp"
#include "derail/tools/progress.hpp"
#include "derail/vector_log/asc_writer.hpp"
#include "derail/vector_log/log_input.hpp"

namespace fs = std::filesystem;
using namespace derail;

namespace {

constexpr const char* kInGuestEnv = "DERAIL_HIL_IN_GUEST";

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

// derail-hil and derail lie side by side in <build>/bin/.
std::string default_derail() {
  const std::string self = self_exe();
  if (self.empty()) return "derail";
  return (fs::path(self).parent_path() / "derail").string();
}

// True when the interface can be opened here; false when this kernel has no SocketCAN or no
// such interface (the cases a user-mode Linux guest fixes). Other errors are reported by the run.
bool bus_available(const std::string& iface) {
  socketcan::CanSocket s;
  const socketcan::Error e = s.open(iface, {});
  return !(e.status == socketcan::Status::can_unsupported || e.status == socketcan::Status::no_such_interface);
}

// Runs this same command line inside hil/vcan-run (a user-mode Linux guest with the interface),
// once for all scenarios. Returns only on failure.
int reexec_in_guest(int argc, char** argv, const std::string& iface, int timeout_s) {
  const std::string vcan_run = std::string(DERAIL_SOURCE_DIR) + "/hil/vcan-run";
  std::vector<std::string> args{vcan_run, "--ifaces", iface, "--timeout", std::to_string(timeout_s), "--", self_exe()};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  setenv(kInGuestEnv, "1", 1);
  std::fprintf(stderr, "derail-hil: no usable %s here; running in user-mode Linux through %s\n", iface.c_str(),
               vcan_run.c_str());
  std::fflush(nullptr);
  execv(cargs[0], cargs.data());
  std::fprintf(stderr, "derail-hil: cannot run %s: %s\n", vcan_run.c_str(), std::strerror(errno));
  return 2;
}

bool guest_needed(const std::string& iface) { return std::getenv(kInGuestEnv) == nullptr && !bus_available(iface); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"derail-hil: replays HIL scenarios against the derail monitor and checks its answers"};
  app.require_subcommand(1);

  std::vector<std::string> scenarios;
  hil::RunOptions run_opts;
  bool no_golden = false;
  CLI::App* run =
      app.add_subcommand("run", "run scenarios live on a CAN interface (default) or offline, and check them");
  run->add_option("scenarios", scenarios, "scenario TOML files")->required()->check(CLI::ExistingFile);
  run->add_flag("--offline", run_opts.offline,
                "replay in virtual time with `derail replay`, compare with the golden output");
  run->add_option("--derail", run_opts.derail_exe,
                  "the derail executable (default: the derail beside derail-hil, <build>/bin/derail)");
  run->add_option("--iface", run_opts.iface, "CAN interface (live)")->capture_default_str();
  run->add_option("--keep", run_opts.keep_dir, "keep inputs, outputs and configurations in this directory");
  run->add_flag("--update-golden", run_opts.update_golden, "offline: rewrite NAME.out.log from this run");
  run->add_flag("--pair", run_opts.pair,
                "run the monitor as a two-channel pair: channel a and a second monitor as channel b, their records "
                "compared every tick");
  run->add_option("--pair-derail", run_opts.pair_exe,
                  "the checker's derail executable (another build; default: the same as --derail)")
      ->check(CLI::ExistingFile);
  run->add_option("--pair-max-missing-ticks", run_opts.pair_max_missing_ticks,
                  "the pair's missing-record limit for this run ([pair] max_missing_ticks; a guest that stalls for "
                  "hundreds of ms needs more than the default 2)")
      ->check(CLI::Range(1, 60));
  run->add_flag("--regenerate", run_opts.regenerate, "rewrite the recording NAME.in.log from the TOML first");
  run->add_flag("--no-golden", no_golden, "offline: do not compare with the golden output");
  run->add_option("--monitor-config", run_opts.monitor_config_override,
                  "use this monitor configuration instead of the scenario's")
      ->check(CLI::ExistingFile);
  run->add_option("--dds-config", run_opts.dds_config,
                  "live DDS scenarios: the input feeder's Cyclone XML (e.g. derail-dds-config --identity publisher)")
      ->check(CLI::ExistingFile);
  run->add_option("--dds-naming", run_opts.dds_naming,
                  "live DDS scenarios: native (derail_track_input) or ros2 (rt/derail/track_input) names, for the "
                  "input feeder and the monitor (--dds-naming)")
      ->check(CLI::IsMember({"native", "ros2"}));
  std::string report_dir;
  run->add_option(
      "--report", report_dir,
      "write the verdict report here: summary.md (every scenario, expectation and verdict) and a plot of each "
      "run, NAME.png");
  bool quiet = false;
  run->add_flag("--quiet", quiet, "no progress on standard error (shown only on a terminal)");
  std::string junit;
  run->add_option("--junit", junit, "write the verdicts as JUnit XML to this file (one testsuite per scenario)");

  std::string gen_scenario, gen_out;
  CLI::App* gen = app.add_subcommand("generate", "write a scenario's input frames as a candump log");
  gen->add_option("scenario", gen_scenario, "scenario TOML file")->required()->check(CLI::ExistingFile);
  gen->add_option("-o,--out", gen_out, "output log: candump, or Vector ASC if it ends in .asc")->required();

  std::string ev_scenario, ev_input, ev_output;
  bool ev_live = false;
  CLI::App* ev =
      app.add_subcommand("evaluate", "check a scenario's expectations against recorded input and output logs");
  ev->add_option("scenario", ev_scenario, "scenario TOML file")->required()->check(CLI::ExistingFile);
  ev->add_option("--input", ev_input, "the input log (time 0 = its first frame)")->required()->check(CLI::ExistingFile);
  ev->add_option("--output", ev_output, "the monitor's output log, in the input's time base")
      ->required()
      ->check(CLI::ExistingFile);
  ev->add_flag("--live", ev_live, "use the live bounds and skip offline_only expectations");
  ev->add_option("--junit", junit, "write the verdicts as JUnit XML to this file");

  hil::ReplayCommandOptions rep;
  CLI::App* rp = app.add_subcommand(
      "replay", "replay a candump, ASC or BLF log onto a CAN interface with its timing, optionally recording");
  rp->add_option("input", rep.input_log, "candump log")->required()->check(CLI::ExistingFile);
  rp->add_option("--iface", rep.iface, "CAN interface")->capture_default_str();
  rp->add_option("--record", rep.record_log,
                 "write what the bus carried meanwhile (input's time base; .asc: Vector ASC)");
  rp->add_flag("--record-all", rep.record_all, "record every frame, not only the monitor's outputs 0x200..0x2FF");
  rp->add_option("--record-extra-s", rep.record_extra_s, "record this long after the last frame, s")
      ->capture_default_str()
      ->check(derail::cli::finite_in(0.0, 3600.0));
  rp->add_option("--loop", rep.loops, "replay the log N times back to back")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  rp->add_option("--lead-s", rep.lead_s, "from opening the bus to the first frame, s")
      ->capture_default_str()
      ->check(derail::cli::finite_in(0.0, 60.0));

  // The chosen subcommand, run once the whole command line has parsed.
  const auto run_chosen = [&]() -> int {
    if (*gen) {
      const hil::ScenarioResult s = hil::load_scenario(gen_scenario);
      if (!s.ok) {
        std::fprintf(stderr, "derail-hil generate: %s\n", s.error.c_str());
        return 2;
      }
      const hil::GenerateResult g = hil::generate_inputs(s.scenario);
      if (!g.ok) {
        std::fprintf(stderr, "derail-hil generate: %s\n", g.error.c_str());
        return 2;
      }
      // -o X.asc writes Vector ASC, anything else a candump log.
      if (vector_log::log_format_of(gen_out) == vector_log::LogFormat::asc) {
        if (const std::string e = vector_log::write_asc_atomically(gen_out, g.inputs.frames); !e.empty()) {
          std::fprintf(stderr, "derail-hil generate: %s\n", e.c_str());
          return 1;
        }
      } else if (const candump::WriteResult w = candump::write_log_atomically(gen_out, g.inputs.frames); !w.ok()) {
        std::fprintf(stderr, "derail-hil generate: %s: %s\n", gen_out.c_str(), w.error.c_str());
        return 1;
      }
      const std::string line =
          fmt::format("wrote {}: {} frames, {} bus actions (not in the log: taken from the TOML at run time)\n",
                      gen_out, g.inputs.frames.size(), g.inputs.actions.size());
      if (const std::string e = files::write_output("-", line, stdout); !e.empty()) {
        std::fprintf(stderr, "derail-hil generate: %s\n", e.c_str());
        return 1;
      }
      return 0;
    }

    if (*ev) {
      const hil::ScenarioResult s = hil::load_scenario(ev_scenario);
      if (!s.ok) {
        std::fprintf(stderr, "derail-hil evaluate: %s\n", s.error.c_str());
        return 2;
      }
      // Held whole for the evaluation, bounded (hil/include/derail/hil/whole_log.hpp).
      const hil::WholeLog in = hil::load_whole_log(ev_input, hil::kMaxWholeInputFrames, "scenario's input");
      const hil::WholeLog out =
          in.ok() ? hil::load_whole_log(ev_output, hil::kMaxWholeOutputFrames, "monitor's output") : hil::WholeLog{};
      if (!in.ok() || !out.ok()) {
        std::fprintf(stderr, "derail-hil evaluate: %s\n", in.ok() ? out.error.c_str() : in.error.c_str());
        return 2;
      }
      hil::EvaluateOptions eo;
      eo.live = ev_live;
      const auto t0 = std::chrono::steady_clock::now();
      hil::ScenarioRun r;
      r.ran = true;
      r.evaluation = hil::evaluate(s.scenario, in.frames, out.frames, eo);
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const hil::Evaluation& e = r.evaluation;
      fmt::print("== {} (evaluate): {}\n", s.scenario.name, s.scenario.description);
      hil::print_evaluation(e, stdout);
      fmt::print("{} {}\n", e.passed() ? "PASS" : "FAIL", s.scenario.name);
      if (!junit.empty()) {
        if (const std::string w = hil::write_junit_report(junit, {s.scenario}, {r}, !ev_live); !w.empty()) {
          std::fprintf(stderr, "derail-hil evaluate: --junit %s\n", w.c_str());
          return 1;
        }
      }
      return e.passed() ? 0 : 1;
    }

    if (*rp) {
      if (guest_needed(rep.iface)) {
        // The guest lives as long as the replay (its scanned span, every loop) and two minutes more.
        return reexec_in_guest(argc, argv, rep.iface, static_cast<int>(120.0 + hil::replay_duration_s(rep)));
      }
      return hil::run_bus_replay_command(rep, stdout, stderr);
    }

    // run
    std::vector<hil::Scenario> loaded;
    double total_s = 0.0;
    for (const std::string& path : scenarios) {
      hil::ScenarioResult s = hil::load_scenario(path);
      if (!s.ok) {
        std::fprintf(stderr, "derail-hil run: %s\n", s.error.c_str());
        return 2;
      }
      total_s += s.scenario.duration_s;
      loaded.push_back(std::move(s.scenario));
    }
    run_opts.compare_golden = !no_golden;
    if (run_opts.derail_exe.empty()) run_opts.derail_exe = default_derail();
    if (!fs::exists(run_opts.derail_exe)) {
      std::fprintf(stderr, "derail-hil run: the derail executable %s does not exist (give --derail PATH)\n",
                   run_opts.derail_exe.c_str());
      return 2;
    }
    run_opts.derail_exe = fs::absolute(run_opts.derail_exe).string();
    if (!run_opts.offline && guest_needed(run_opts.iface)) {
      // Real time plus the monitor's start-up (curving map: ~10 s natively, slower in the guest).
      const int timeout_s = static_cast<int>(total_s) + 90 * static_cast<int>(loaded.size()) + 120;
      return reexec_in_guest(argc, argv, run_opts.iface, timeout_s);
    }
    if (!report_dir.empty()) {
      std::error_code ec;
      fs::create_directories(report_dir, ec);
      if (ec) {
        std::fprintf(stderr, "derail-hil run: --report %s: %s\n", report_dir.c_str(), ec.message().c_str());
        return 2;
      }
    }
    int failed = 0;
    bool report_failed = false;
    double wall_s = 0.0;
    std::vector<hil::ScenarioRun> runs;
    runs.reserve(loaded.size());
    // A line of its own after each scenario: the scenarios' verdict lines share the terminal.
    tools::ProgressReporter progress(stderr, "derail-hil run", static_cast<long>(loaded.size()),
                                     tools::progress_wanted(stderr, quiet), tools::ProgressReporter::Style::lines);
    for (const hil::Scenario& sc : loaded) {
      runs.push_back(hil::run_scenario(sc, run_opts, stdout));
      progress.step();
      const hil::ScenarioRun& r = runs.back();
      wall_s += r.wall_s;
      if (!r.passed()) ++failed;
    }
    if (!report_dir.empty()) {
      // The picture of each run beside the verdicts, drawn from its input and output frames.
      std::vector<hil::ReportEntry> entries;
      for (std::size_t i = 0; i < loaded.size(); ++i) {
        hil::ReportEntry e{&loaded[i], &runs[i], {}, {}};
        if (!runs[i].output.empty()) {
          const std::string name = loaded[i].name + ".png";
          const tools::PlotResult p =
              tools::plot_monitor_run((fs::path(report_dir) / name).string(), runs[i].input, runs[i].output,
                                      fmt::format("{} ({})", loaded[i].name, run_opts.offline ? "offline" : "live"));
          if (p.ok) {
            e.plot = name;
          } else {
            e.plot_error = p.message;
            std::fprintf(stderr, "derail-hil run: --report: %s\n", p.message.c_str());
            report_failed = true;
          }
        }
        entries.push_back(e);
      }
      const std::string summary = (fs::path(report_dir) / "summary.md").string();
      if (const std::string e =
              files::write_file_atomically(summary, hil::verdict_report_markdown(entries, run_opts.offline, wall_s));
          !e.empty()) {
        std::fprintf(stderr, "derail-hil run: --report %s\n", e.c_str());
        report_failed = true;
      } else {
        fmt::print("derail-hil: verdict report {}\n", summary);
      }
    }
    if (!junit.empty()) {
      if (const std::string e = hil::write_junit_report(junit, loaded, runs, run_opts.offline); !e.empty()) {
        std::fprintf(stderr, "derail-hil run: --junit %s\n", e.c_str());
        report_failed = true;
      }
    }
    fmt::print("derail-hil: {} of {} scenarios passed ({}, {:.1f} s)\n",
               loaded.size() - static_cast<std::size_t>(failed), loaded.size(), run_opts.offline ? "offline" : "live",
               wall_s);
    return failed == 0 && !report_failed ? 0 : 1;
  };
  // CLI errors exit 2 and a failed write to standard output 1 (derail::cli::run_command_line).
  int exit_status = 0;
  app.callback([&] { exit_status = run_chosen(); });
  return derail::cli::run_command_line(app, argc, argv, exit_status, "derail-hil");
}
