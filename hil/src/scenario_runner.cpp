#include "derail/hil/scenario_runner.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <toml++/toml.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "derail/files/atomic_file.hpp"
#include "derail/hil/input_generator.hpp"
#include "derail/hil/live_run.hpp"
#include "derail/hil/pair_records.hpp"
#include "derail/hil/whole_log.hpp"
#include "derail/toml_reader/toml_reader.hpp"

extern char** environ;

namespace derail::hil {
namespace {

namespace fs = std::filesystem;

// Two files compared byte for byte in 64 KiB blocks (a golden and this run's output), never held
// whole: equal, and each one's size (ok_* false when it cannot be read).
struct FileComparison {
  bool ok_a = false, ok_b = false, equal = false;
  std::uint64_t size_a = 0, size_b = 0;
};
FileComparison compare_files(const std::string& a, const std::string& b) {
  FileComparison c;
  std::ifstream in_a(a, std::ios::binary), in_b(b, std::ios::binary);
  c.ok_a = static_cast<bool>(in_a);
  c.ok_b = static_cast<bool>(in_b);
  if (!c.ok_a || !c.ok_b) return c;
  std::vector<char> block_a(64 * 1024), block_b(64 * 1024);
  c.equal = true;
  for (;;) {
    in_a.read(block_a.data(), static_cast<std::streamsize>(block_a.size()));
    in_b.read(block_b.data(), static_cast<std::streamsize>(block_b.size()));
    const auto n_a = static_cast<std::size_t>(in_a.gcount()), n_b = static_cast<std::size_t>(in_b.gcount());
    c.size_a += n_a;
    c.size_b += n_b;
    if (n_a != n_b || std::memcmp(block_a.data(), block_b.data(), n_a) != 0) c.equal = false;
    if (n_a == 0 && n_b == 0) break;
    if (in_a.bad() || in_b.bad()) {
      c.ok_a = !in_a.bad();
      c.ok_b = !in_b.bad();
      c.equal = false;
      break;
    }
  }
  return c;
}

// A work directory: --keep DIR, or a fresh temp dir removed at the end.
class WorkDir {
 public:
  explicit WorkDir(const std::string& keep) {
    if (!keep.empty()) {
      std::error_code ec;
      fs::create_directories(keep, ec);
      if (ec) {
        error_ = fmt::format("--keep {}: {}", keep, ec.message());
        return;
      }
      path_ = keep;
      return;
    }
    std::string tmpl = (fs::temp_directory_path() / "derail-hil.XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) {
      error_ = fmt::format("cannot create a temp dir {}: {}", tmpl, std::strerror(errno));
      return;
    }
    path_ = tmpl;
    temporary_ = true;
  }
  ~WorkDir() {
    if (temporary_) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const std::string& error() const { return error_; }
  std::string file(const std::string& name) const { return (fs::path(path_) / name).string(); }

 private:
  std::string path_;
  std::string error_;
  bool temporary_ = false;
};

// Written whole or not at all (the monitor reads it): a temporary file, then a rename.
bool write_merged(const toml::table& merged, const std::string& file, std::string& path, std::string& error) {
  path = file;
  std::ostringstream text;
  text << merged << '\n';
  error = files::write_file_atomically(path, text.str());
  return error.empty();
}

// The monitor configuration of a run: the override, or the scenario's file with its inline
// [monitor] overrides merged in, and a pair's missing-record limit (written to the work dir), or
// none.
bool monitor_config(const Scenario& sc, const RunOptions& o, const WorkDir& work, std::string& path,
                    std::string& error) {
  const bool pair_limit = o.pair && o.pair_max_missing_ticks > 0;
  if (!o.monitor_config_override.empty() && !pair_limit) {
    path = o.monitor_config_override;
    return true;
  }
  if (sc.monitor_inline.empty() && !pair_limit) {
    path = sc.monitor_config;
    return true;
  }
  toml::table merged;
  if (const std::string& base = o.monitor_config_override.empty() ? sc.monitor_config : o.monitor_config_override;
      !base.empty()) {
    toml_reader::TomlParse file = toml_reader::parse_toml_file(base);
    if (!file.table) {
      error = fmt::format("{}: monitor configuration: {}", sc.source_path, file.error);
      return false;
    }
    merged = std::move(*file.table);
  }
  if (pair_limit) merged.insert_or_assign("pair", toml::table{{"max_missing_ticks", o.pair_max_missing_ticks}});
  if (!o.monitor_config_override.empty())
    return write_merged(merged, work.file(sc.name + ".monitor.toml"), path, error);
  const toml_reader::TomlParse inline_parse = toml_reader::parse_toml(sc.monitor_inline, sc.source_path);
  if (!inline_parse.table) {
    error = fmt::format("{}: inline [monitor] configuration: {}", sc.source_path, inline_parse.error);
    return false;
  }
  for (const auto& [section, node] : *inline_parse.table) {
    const toml::table* t = node.as_table();
    toml::table* into = merged[section].as_table();
    if (t != nullptr && into != nullptr) {
      for (const auto& [k, v] : *t) into->insert_or_assign(k, v);
    } else {
      merged.insert_or_assign(section, node);
    }
  }
  return write_merged(merged, work.file(sc.name + ".monitor.toml"), path, error);
}

// Runs a child process to completion; its exit status, or -1 with error set.
int spawn_and_wait(const std::vector<std::string>& argv, std::string& error) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (rc != 0) {
    error = fmt::format("cannot start {}: {}", argv[0], std::strerror(rc));
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      error = fmt::format("waitpid {}: {}", argv[0], std::strerror(errno));
      return -1;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

void print_verdict(const Verdict& v, std::FILE* out) {
  fmt::print(out, "  {}  {}: expected {}; seen {}\n", to_string(v.result), v.name, v.expected, v.seen);
}

}  // namespace

std::string recording_path(const Scenario& sc) {
  return (fs::path(sc.source_path).parent_path() / (sc.name + ".in.log")).string();
}
std::string golden_path(const Scenario& sc) {
  return (fs::path(sc.source_path).parent_path() / (sc.name + ".out.log")).string();
}

ScenarioInput scenario_input(const Scenario& sc, bool regenerate) {
  ScenarioInput in;
  const std::string rec = recording_path(sc);
  if (!regenerate && fs::exists(rec)) {
    WholeLog log = load_whole_log(rec, kMaxWholeInputFrames, "scenario's input");
    if (!log.ok()) {
      in.error = log.error;
      return in;
    }
    in.frames = std::move(log.frames);
    in.origin = "recording " + rec;
  } else {
    GenerateResult g = generate_inputs(sc);
    if (!g.ok) {
      in.error = g.error;
      return in;
    }
    in.frames = std::move(g.inputs.frames);
    in.origin = "generated from " + sc.source_path;
    if (regenerate) {
      const candump::WriteResult w = candump::write_log_atomically(rec, in.frames);
      if (!w.ok()) {
        in.error = fmt::format("{}: {}", rec, w.error);
        return in;
      }
      in.origin = "regenerated " + rec;
    }
  }
  if (in.frames.empty()) {
    in.error = fmt::format("{}: no input frames", sc.name);
    return in;
  }
  in.ok = true;
  return in;
}

void print_evaluation(const Evaluation& ev, std::FILE* out) {
  for (const Verdict& v : ev.verdicts) print_verdict(v, out);
  fmt::print(out, "  latency input -> level change: {} changes, p50 {:.2f} ms, max {:.2f} ms\n", ev.latency.count,
             ev.latency.p50_ms, ev.latency.max_ms);
}

ScenarioRun run_scenario(const Scenario& sc, const RunOptions& o, std::FILE* out) {
  const auto t_start = std::chrono::steady_clock::now();
  ScenarioRun run;
  fmt::print(out, "== {} ({}): {}\n", sc.name, o.offline ? "offline" : "live", sc.description);
  std::fflush(out);
  const auto finish = [&]() -> ScenarioRun& {
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    if (!run.ran) fmt::print(out, "  FAIL  run: {}\n", run.error);
    fmt::print(out, "{} {}: {} of {} expectations hold{} ({:.1f} s)\n", run.passed() ? "PASS" : "FAIL", sc.name,
               std::count_if(run.evaluation.verdicts.begin(), run.evaluation.verdicts.end(),
                             [](const Verdict& v) { return v.result == VerdictResult::pass; }),
               run.evaluation.verdicts.size(), run.golden_matches ? "" : ", golden output differs", run.wall_s);
    std::fflush(out);
    return run;
  };
  WorkDir work(o.keep_dir);
  if (!work.error().empty()) {
    run.error = work.error();
    return finish();
  }
  ScenarioInput input = scenario_input(sc, o.regenerate);
  if (!input.ok) {
    run.error = input.error;
    return finish();
  }
  fmt::print(out, "  input: {} frames, {}\n", input.frames.size(), input.origin);
  run.input_origin = input.origin;
  const std::vector<BusAction> actions = bus_actions(sc, input.frames.front().time_ns);
  std::string config, error;
  RunOptions po = o;
  po.pair = o.pair || sc.pair.has_value();  // a [pair] scenario runs as a pair
  if (!monitor_config(sc, po, work, config, error)) {
    run.error = error;
    return finish();
  }
  std::vector<candump::LoggedFrame> output;
  std::vector<Verdict> pair_results;
  int monitor_exit_status = 0;
  if (o.offline) {
    const std::string in_path = work.file(sc.name + ".in.log");
    const std::string out_path = work.file(sc.name + ".out.log");
    const candump::WriteResult w =
        candump::write_log_atomically(in_path, without_interface_down(input.frames, actions));
    if (!w.ok()) {
      run.error = fmt::format("{}: {}", in_path, w.error);
      return finish();
    }
    std::vector<std::string> argv{o.derail_exe, "replay", in_path, "--out", out_path, "--quiet"};
    if (po.pair) {
      argv.emplace_back("--channel");
      argv.emplace_back("a");
    }
    if (!config.empty()) {
      argv.push_back("--config");
      argv.push_back(config);
    }
    const int rc = spawn_and_wait(argv, error);
    if (rc != 0) {
      run.error = rc < 0 ? error : fmt::format("{} replay exited with status {}", o.derail_exe, rc);
      return finish();
    }
    WholeLog log = load_whole_log(out_path, kMaxWholeOutputFrames, "monitor's output");
    if (!log.ok()) {
      run.error = log.error;
      return finish();
    }
    output = std::move(log.frames);
    std::vector<candump::LoggedFrame> master_bus;
    if (po.pair) {
      master_bus = std::move(output);
      PairOfflineRun p = run_pair_offline(sc, without_interface_down(input.frames, actions), master_bus, config, po,
                                          work.file(sc.name));
      if (!p.error.empty()) {
        run.error = p.error;
        return finish();
      }
      output = std::move(p.master_outputs);
      pair_results = std::move(p.verdicts);
    }
    const std::string golden = golden_path(sc);
    if (o.update_golden && po.pair) {
      run.error = "--update-golden with --pair: the golden output is a monitor's alone";
      return finish();
    }
    if (o.update_golden) {
      const candump::WriteResult g = candump::write_log_atomically(golden, output);
      if (!g.ok()) {
        run.error = fmt::format("{}: {}", golden, g.error);
        return finish();
      }
      fmt::print(out, "  updated the golden output {}\n", golden);
    } else if (o.compare_golden && po.pair) {
      // A [pair] scenario has no golden (a fault on one side changes the master's outputs).
      if (!sc.pair) {
        // Not a verdict: a paired channel stamps an input with the time of the tick that takes it (the
        // same in both channels), a monitor alone with its arrival, so an input within a tick of a
        // staleness limit may be judged a tick apart. Shown for what it is.
        const WholeLog g = load_whole_log(golden, kMaxWholeOutputFrames, "golden output");
        std::size_t differing = g.frames.size() > output.size() ? g.frames.size() - output.size() : 0;
        for (std::size_t i = 0; i < std::min(g.frames.size(), output.size()); ++i)
          differing += g.frames[i] != output[i];
        fmt::print(out, "  note  the master's outputs against the golden of a monitor alone: {}\n",
                   !g.ok()          ? g.error
                   : differing == 0 ? std::string("identical")
                                    : fmt::format("{} of {} frames differ", differing, g.frames.size()));
      }
    } else if (o.compare_golden) {
      const FileComparison cmp = compare_files(out_path, golden);
      run.golden_matches = cmp.ok_a && cmp.ok_b && cmp.equal;
      Verdict v{"golden output", run.golden_matches ? VerdictResult::pass : VerdictResult::fail,
                fmt::format("byte for byte {}", golden),
                !cmp.ok_b            ? "no golden file (run with --update-golden)"
                : run.golden_matches ? "identical"
                                     : fmt::format("differs ({} vs {} bytes); the monitor's behaviour changed: "
                                                   "compare with --keep DIR, regenerate with --update-golden in a "
                                                   "commit that says why",
                                                   cmp.size_a, cmp.size_b)};
      run.golden = fmt::format("{}: {}", v.expected, v.seen);
      print_verdict(v, out);
    }
  } else {
    LiveRunOptions lo;
    lo.iface = o.iface;
    lo.derail_exe = o.derail_exe;
    lo.monitor_config = config;
    lo.dds_inputs = sc.transport == Transport::dds;
    lo.dds_config = o.dds_config;
    lo.dds_naming = o.dds_naming;
    // Recorded as it comes into the work directory (with --keep, the kept NAME.live.out.log).
    const std::string out_kept = work.file(sc.name + ".live.out.log");
    lo.record_log = out_kept;
    if (po.pair) lo.pair_checker_exe = o.pair_exe.empty() ? o.derail_exe : o.pair_exe;
    LiveRunResult live = run_live(input.frames, actions, lo);
    if (!live.ok) {
      run.error = fmt::format("live run: {}\n--- monitor log ---\n{}", live.error, live.monitor_log);
      return finish();
    }
    fmt::print(out,
               "  bus: {} frames sent, {} send failures, send - scheduled p50 {:.0f} us, p99 {:.0f} us, max {:.0f} us; "
               "monitor exit status {}\n",
               live.timing.frames_sent, live.timing.send_failures, live.timing.p50_us, live.timing.p99_us,
               live.timing.max_us, live.monitor_exit_status);
    output = std::move(live.output);
    monitor_exit_status = live.monitor_exit_status;
    if (po.pair) {
      // Both channels' records are on the recorded bus; what came after the stop is not judged.
      pair_results = pair_verdicts(compare_pair_records(output, output, live.stop_ns));
      output = without_records(output);
      const std::size_t at = live.checker_log.rfind("pair: channel b (checker)");
      const std::string line = at == std::string::npos
                                   ? std::string("no pair line in its output")
                                   : live.checker_log.substr(at, live.checker_log.find('\n', at) - at);
      const bool agreed = at != std::string::npos && line.find(", agree;") != std::string::npos;
      pair_results.push_back(Verdict{"pair checker's verdict", agreed ? VerdictResult::pass : VerdictResult::fail,
                                     "the checker's summary: the pair agreed", line});
    }
    if (!o.keep_dir.empty()) {
      // Kept whole or not at all, like every file written; a failure is the run's error.
      // The output is there already: the recording (lo.record_log).
      const std::string in_kept = work.file(sc.name + ".in.log");
      const std::string log_kept = work.file(sc.name + ".monitor.log");
      if (const candump::WriteResult w = candump::write_log_atomically(in_kept, input.frames); !w.ok()) {
        run.error = fmt::format("--keep {}: {}", in_kept, w.error);
        return finish();
      }
      if (const std::string e = files::write_file_atomically(log_kept, live.monitor_log); !e.empty()) {
        run.error = fmt::format("--keep {}", e);
        return finish();
      }
    }
  }
  run.ran = true;
  EvaluateOptions eo;
  eo.live = !o.offline;
  run.evaluation = evaluate(sc, input.frames, output, eo);
  run.evaluation.verdicts.insert(run.evaluation.verdicts.end(), pair_results.begin(), pair_results.end());
  if (!o.offline) {
    // Stopped with SIGINT after the tail, the monitor must exit cleanly.
    run.evaluation.verdicts.push_back(
        {"monitor exit", monitor_exit_status == 0 ? VerdictResult::pass : VerdictResult::fail,
         "exit status 0 after SIGINT", fmt::format("exit status {}", monitor_exit_status)});
  }
  print_evaluation(run.evaluation, out);
  run.input = std::move(input.frames);
  run.output = std::move(output);
  return finish();
}

}  // namespace derail::hil
