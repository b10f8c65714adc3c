#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "derail/can/frame_set.hpp"
#include "derail/candump/log_writer.hpp"
#include "derail/hil/pair_records.hpp"
#include "derail/hil/scenario_runner.hpp"
#include "derail/hil/whole_log.hpp"

extern char** environ;

namespace derail::hil {
namespace {

// The bus two logs make: by time, the first's frame first at equal times (a frame the checker
// takes in a tick came before the master's record of it).
std::vector<candump::LoggedFrame> merged(const std::vector<candump::LoggedFrame>& a,
                                         const std::vector<candump::LoggedFrame>& b) {
  std::vector<candump::LoggedFrame> out;
  out.reserve(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out),
             [](const candump::LoggedFrame& x, const candump::LoggedFrame& y) { return x.time_ns < y.time_ns; });
  return out;
}

// `derail replay IN --channel CH --out OUT --quiet [--config C]`, its output read back.
bool replay_as(const std::string& exe, const std::string& channel, const std::string& in, const std::string& out,
               const std::string& config, std::vector<candump::LoggedFrame>& frames, std::string& error) {
  std::vector<std::string> argv{exe, "replay", in, "--channel", channel, "--out", out, "--quiet"};
  if (!config.empty()) {
    argv.emplace_back("--config");
    argv.push_back(config);
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (const int rc = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ); rc != 0) {
    error = fmt::format("cannot start {}: {}", exe, std::strerror(rc));
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      error = fmt::format("waitpid {}: {}", exe, std::strerror(errno));
      return false;
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = fmt::format("{} replay --channel {} of {} failed (status {})", exe, channel, in, status);
    return false;
  }
  WholeLog log = load_whole_log(out, kMaxWholeOutputFrames, "channel's output");
  if (!log.ok()) {
    error = log.error;
    return false;
  }
  frames = std::move(log.frames);
  return true;
}

bool write(const std::string& path, const std::vector<candump::LoggedFrame>& frames, std::string& error) {
  const candump::WriteResult w = candump::write_log_atomically(path, frames);
  if (!w.ok()) error = fmt::format("{}: {}", path, w.error);
  return w.ok();
}

// The checker's side of the bus: the train's frames and the master's, less the scenario's fault.
std::vector<candump::LoggedFrame> checker_side(const Scenario& sc, const std::vector<candump::LoggedFrame>& input,
                                               const std::vector<candump::LoggedFrame>& master_bus) {
  std::vector<candump::LoggedFrame> bus = merged(input, master_bus);
  if (!sc.pair || sc.pair->fault == PairFault::none || input.empty()) return bus;
  const std::int64_t t0 = input.front().time_ns;
  const auto at = [&](double s) { return t0 + static_cast<std::int64_t>(s * 1e9); };
  if (sc.pair->fault == PairFault::checker_loses_input) {
    const auto lost = std::find_if(bus.begin(), bus.end(), [&](const candump::LoggedFrame& f) {
      return f.time_ns >= at(sc.pair->at_s) && f.id == static_cast<std::uint32_t>(can::MessageId::vehicle_motion);
    });
    if (lost != bus.end()) bus.erase(lost);
  } else {
    std::erase_if(bus, [&](const candump::LoggedFrame& f) {
      return is_record_frame(f) && f.time_ns >= at(sc.pair->at_s) && f.time_ns < at(sc.pair->to_s);
    });
  }
  return bus;
}

// With a fault: the pair failed after it (the first record that differs or is missing).
Verdict fault_seen(const Scenario& sc, const PairRecords& r) {
  const bool failed = r.differing > 0 || r.missing > 0;
  const std::int64_t tick = r.first_difference_tick >= 0 ? r.first_difference_tick : r.first_missing_tick;
  return Verdict{"pair fault seen", failed ? VerdictResult::pass : VerdictResult::fail,
                 fmt::format("the pair fails after the fault at {:.3f} s", sc.pair->at_s),
                 failed ? fmt::format("the checker's records part from the master's at tick {}", tick)
                        : std::string("the records never parted")};
}

}  // namespace

PairOfflineRun run_pair_offline(const Scenario& sc, const std::vector<candump::LoggedFrame>& input,
                                const std::vector<candump::LoggedFrame>& master_bus, const std::string& config,
                                const RunOptions& o, const std::string& work_prefix) {
  PairOfflineRun run;
  const std::string checker_exe = o.pair_exe.empty() ? o.derail_exe : o.pair_exe;
  std::vector<candump::LoggedFrame> checker_bus, master_again;
  if (!write(work_prefix + ".pair.bus.log", checker_side(sc, input, master_bus), run.error) ||
      !replay_as(checker_exe, "b", work_prefix + ".pair.bus.log", work_prefix + ".pair.checker.log", config,
                 checker_bus, run.error))
    return run;
  // The master again, hearing the checker's records.
  if (!write(work_prefix + ".pair.both.log", merged(input, checker_bus), run.error) ||
      !replay_as(o.derail_exe, "a", work_prefix + ".pair.both.log", work_prefix + ".pair.master.log", config,
                 master_again, run.error))
    return run;
  // Over the master's first run: the logs that follow it end a tick or two later.
  const std::int64_t end_ns = master_bus.empty() ? 0 : master_bus.back().time_ns;
  std::erase_if(master_again, [end_ns](const candump::LoggedFrame& f) { return f.time_ns > end_ns; });
  run.master_outputs = without_records(master_again);
  const PairRecords records = compare_pair_records(master_bus, checker_bus, INT64_MAX);
  if (sc.pair && sc.pair->fault != PairFault::none) {
    run.verdicts.push_back(fault_seen(sc, records));
    return run;
  }
  run.verdicts = pair_verdicts(records);
  const bool same = run.master_outputs == without_records(master_bus);
  run.verdicts.push_back(Verdict{"pair master hears the checker", same ? VerdictResult::pass : VerdictResult::fail,
                                 "the master's outputs with the checker's records heard the same as without",
                                 same ? "the same" : "they differ: the master found a disagreement"});
  return run;
}

}  // namespace derail::hil
