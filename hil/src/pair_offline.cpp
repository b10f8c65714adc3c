#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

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

}  // namespace

std::vector<Verdict> run_pair_offline(const std::string& /*input_path*/, const std::vector<candump::LoggedFrame>& input,
                                      const std::vector<candump::LoggedFrame>& master_bus, const std::string& config,
                                      const RunOptions& o, const std::string& work_prefix, std::string& error) {
  const std::string checker_exe = o.pair_exe.empty() ? o.derail_exe : o.pair_exe;
  // The checker on the bus as it sees it: the train's frames and the master's.
  const std::vector<candump::LoggedFrame> bus = merged(input, master_bus);
  std::vector<candump::LoggedFrame> checker_bus, master_again;
  if (!write(work_prefix + ".pair.bus.log", bus, error) ||
      !replay_as(checker_exe, "b", work_prefix + ".pair.bus.log", work_prefix + ".pair.checker.log", config,
                 checker_bus, error))
    return {};
  // The master again, hearing the checker's records: the same outputs if it agreed.
  if (!write(work_prefix + ".pair.both.log", merged(input, checker_bus), error) ||
      !replay_as(o.derail_exe, "a", work_prefix + ".pair.both.log", work_prefix + ".pair.master.log", config,
                 master_again, error))
    return {};
  std::vector<Verdict> v = pair_verdicts(compare_pair_records(master_bus, checker_bus, INT64_MAX));
  // Over the master's first run: the logs that follow it end a tick or two later.
  const std::int64_t end_ns = master_bus.empty() ? 0 : master_bus.back().time_ns;
  std::erase_if(master_again, [end_ns](const candump::LoggedFrame& f) { return f.time_ns > end_ns; });
  const bool same = without_records(master_again) == without_records(master_bus);
  v.push_back(Verdict{"pair master hears the checker", same ? VerdictResult::pass : VerdictResult::fail,
                      "the master's outputs with the checker's records heard the same as without",
                      same ? "the same" : "they differ: the master found a disagreement"});
  return v;
}

}  // namespace derail::hil
