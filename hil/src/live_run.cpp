// run_live: see live_run.hpp.
#include "derail/hil/live_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "derail/clocks/clocks.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/domain_config.hpp"
#include "derail/dds/participant.hpp"
#include "derail/hil/bus_recorder.hpp"
#include "derail/hil/bus_replayer.hpp"
#include "derail/hil/dds_input_feeder.hpp"
#include "derail/hil/whole_log.hpp"

namespace derail::hil {
namespace {

constexpr std::string_view kReadyLine = "derail monitor: on ";
constexpr std::uint32_t kMonitorDdsDomainId = 0;  // the monitor's (firmware/linux_port/src/monitor_command.cpp)

using clocks::monotonic_ns;

void sleep_s(double s) {
  if (s <= 0) return;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(s);
  ts.tv_nsec = static_cast<long>((s - static_cast<double>(ts.tv_sec)) * 1e9);
  while (nanosleep(&ts, &ts) == EINTR) {}
}

std::int64_t seconds_to_ns(double s) { return static_cast<std::int64_t>(s * 1e9); }

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int decode_wait_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// The monitor as a child process whose stdout and stderr go to a file. Killed (SIGKILL) and
// reaped on destruction if still running: no path leaves it behind.
class MonitorProcess {
 public:
  ~MonitorProcess() {
    kill_and_reap();
    if (!log_path_.empty()) (void)::unlink(log_path_.c_str());
  }

  // Returns an error message, empty on success.
  std::string spawn(const std::vector<std::string>& args) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/derail-hil-monitor.XXXXXX";
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) return fmt::format("cannot create the monitor's log file {}: {}", pattern, std::strerror(errno));
    log_path_ = pattern;
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      const int e = errno;
      ::close(fd);
      return fmt::format("fork for {}: {}", args[0], std::strerror(e));
    }
    if (pid == 0) {
      // Child: only async-signal-safe calls until exec. Dies with its parent.
      (void)::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
      ::execv(argv[0], argv.data());
      const char msg[] = "derail-hil: exec of the monitor failed\n";
      (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
      ::_exit(127);
    }
    ::close(fd);
    pid_ = pid;
    return {};
  }

  // True if the child has exited (status then set).
  bool poll_exit() {
    if (pid_ <= 0) return true;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      exit_status_ = decode_wait_status(status);
      pid_ = -1;
      return true;
    }
    return false;
  }

  // Waits up to timeout_s for the exit; false on timeout.
  bool wait_exit(double timeout_s) {
    const std::int64_t until = monotonic_ns() + seconds_to_ns(timeout_s);
    while (!poll_exit()) {
      if (monotonic_ns() > until) return false;
      sleep_s(0.02);
    }
    return true;
  }

  void signal(int sig) const {
    if (pid_ > 0) (void)::kill(pid_, sig);
  }

  void kill_and_reap() {
    if (pid_ <= 0) return;
    (void)::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
    exit_status_ = decode_wait_status(status);
    pid_ = -1;
  }

  std::string log() const { return log_path_.empty() ? std::string() : read_whole_file(log_path_); }
  int exit_status() const { return exit_status_; }

 private:
  pid_t pid_ = -1;
  int exit_status_ = -1;
  std::string log_path_;
};

// Waits for the ready line of `monitor`; "" or why not.
std::string wait_ready(MonitorProcess& monitor, const std::string& exe, double timeout_s) {
  // The ready line comes after the monitor's start-up (the curving map when prediction is on).
  const std::int64_t ready_until = monotonic_ns() + seconds_to_ns(timeout_s);
  for (;;) {
    if (monitor.log().find(kReadyLine) != std::string::npos) return {};
    if (monitor.poll_exit()) {
      return fmt::format(
          "derail monitor ({}) exited with status {} before printing its ready line \"{}...\"; its output:\n{}", exe,
          monitor.exit_status(), kReadyLine, monitor.log());
    }
    if (monotonic_ns() > ready_until) {
      return fmt::format(
          "derail monitor ({}) did not print its ready line \"{}...\" within {} s; its output so far:\n{}", exe,
          kReadyLine, timeout_s, monitor.log());
    }
    sleep_s(0.05);
  }
}

}  // namespace

LiveRunResult run_live(const std::vector<candump::LoggedFrame>& input, std::span<const BusAction> actions,
                       const LiveRunOptions& o) {
  LiveRunResult r;
  if (input.empty()) {
    r.error = "run_live: the input log has no frames";
    return r;
  }
  if (o.derail_exe.empty()) {
    r.error = "run_live: no derail executable given (LiveRunOptions::derail_exe)";
    return r;
  }
  const std::int64_t t0 = input.front().time_ns;
  std::int64_t last = t0;
  for (const candump::LoggedFrame& f : input) last = std::max(last, f.time_ns);
  for (const BusAction& a : actions) last = std::max(last, a.time_ns);
  const double log_s = static_cast<double>(last - t0) * 1e-9;
  const double monitor_s = o.monitor_seconds > 0 ? o.monitor_seconds : log_s + o.tail_s + o.lead_s + 30.0;

  std::vector<std::string> args = {o.derail_exe, "monitor", "--can", o.iface};
  if (o.dds_inputs) args.emplace_back("--dds");
  if (o.dds_inputs && !o.dds_naming.empty()) {
    args.emplace_back("--dds-naming");
    args.push_back(o.dds_naming);
  }
  if (!o.monitor_config.empty()) {
    args.emplace_back("--config");
    args.push_back(o.monitor_config);
  }
  args.emplace_back("--seconds");
  args.push_back(fmt::format("{:.3f}", monitor_s));
  const bool pair = !o.pair_checker_exe.empty();
  std::vector<std::string> checker_args = args;
  if (pair) {
    checker_args[0] = o.pair_checker_exe;
    checker_args.insert(checker_args.end(), {"--channel", "b"});
    args.insert(args.end(), {"--channel", "a"});
  }

  MonitorProcess monitor, checker;
  const auto finish_with_error = [&](std::string why) {
    monitor.kill_and_reap();
    checker.kill_and_reap();
    r.checker_log = checker.log();
    r.error = std::move(why);
    r.monitor_log = monitor.log();
    r.monitor_exit_status = monitor.exit_status();
    return r;
  };
  // A pair's checker first: it waits for the master's first record.
  if (pair) {
    if (std::string e = checker.spawn(checker_args); !e.empty()) return finish_with_error(e);
    if (std::string e = wait_ready(checker, o.pair_checker_exe, o.ready_timeout_s); !e.empty())
      return finish_with_error("checker: " + e);
  }
  if (std::string e = monitor.spawn(args); !e.empty()) return finish_with_error(e);
  if (std::string e = wait_ready(monitor, o.derail_exe, o.ready_timeout_s); !e.empty()) return finish_with_error(e);

  // DDS inputs: the monitor's loopback domain (id 0, no discovery tag).
  dds::Domain domain;
  dds::Participant participant;
  DdsInputFeeder feeder;
  if (o.dds_inputs) {
    std::string why;
    const dds::DdsStatus opened =
        o.dds_config.empty() ? domain.open(kMonitorDdsDomainId, dds::loopback_domain_config_xml(kMonitorDdsDomainId))
                             : domain.open_from_file(kMonitorDdsDomainId, o.dds_config, why);
    if (opened != dds::DdsStatus::ok) {
      return finish_with_error(
          fmt::format("run_live: DDS domain {}: {}", kMonitorDdsDomainId, why.empty() ? domain.error() : why));
    }
    if (const dds::DdsStatus s =
            participant.open(domain, dds::parse_naming(o.dds_naming).value_or(dds::Naming::native));
        s != dds::DdsStatus::ok) {
      return finish_with_error(fmt::format("run_live: DDS participant: {}", dds::to_string(s)));
    }
    feeder.prepare(input);
    if (const dds::DdsStatus s = feeder.open(participant); s != dds::DdsStatus::ok) {
      return finish_with_error(fmt::format("run_live: DDS writer of {}: {}",
                                           dds::topic_name(dds::Topic::track_input, participant.naming()),
                                           dds::to_string(s)));
    }
    const std::int64_t match_until = monotonic_ns() + seconds_to_ns(o.dds_match_timeout_s);
    while (feeder.readers_matched() == 0) {
      if (monitor.poll_exit()) {
        return finish_with_error(fmt::format("derail monitor exited with status {} while waiting for its DDS reader",
                                             monitor.exit_status()));
      }
      if (monotonic_ns() > match_until) {
        return finish_with_error(
            fmt::format("run_live: no reader of {} (the monitor's --dds) matched "
                        "our writer within {} s on the loopback domain",
                        dds::topic_name(dds::Topic::track_input, participant.naming()), o.dds_match_timeout_s));
      }
      sleep_s(0.02);
    }
    // Matching is two-sided: our writer has seen the reader; give the reader time to see us.
    sleep_s(o.dds_settle_s);
  }

  BusReplayer replayer;
  if (const socketcan::Error e = replayer.open(o.iface); !e.ok()) {
    return finish_with_error("run_live: replayer: " + e.message());
  }
  // The time base first: a recording to a file is written in it as the frames come.
  const ReplayTimeBase base = time_base_starting_in(seconds_to_ns(o.lead_s), t0);
  std::unique_ptr<RecordWriter> writer;
  if (!o.record_log.empty()) {
    RecordWriter::OpenResult created = RecordWriter::create(o.record_log, base, input.front().iface);
    if (!created.ok()) return finish_with_error("run_live: recording: " + created.error);
    writer = std::move(created.writer);
  }
  BusRecorder recorder;
  RecorderOptions ro;
  ro.iface = o.iface;
  ro.all_frames = o.record_all_frames;
  if (const socketcan::Error e = recorder.start(ro, writer.get()); !e.ok()) {
    return finish_with_error("run_live: recorder: " + e.message());
  }
  ReplayOptions po;
  po.dds = o.dds_inputs ? &feeder : nullptr;
  const ReplayReport report = replayer.replay(input, actions, base, po);
  r.timing = report.timing;
  // The tail: from the last frame's scheduled time, not from whenever the replay returned.
  const std::int64_t tail_until = base.start_monotonic_ns + (last - t0) + seconds_to_ns(o.tail_s);
  sleep_s(static_cast<double>(tail_until - monotonic_ns()) * 1e-9);

  const bool exited_early = monitor.poll_exit() || (pair && checker.poll_exit());
  r.stop_ns = t0 + (monotonic_ns() - base.start_monotonic_ns);
  monitor.signal(SIGINT);
  checker.signal(SIGINT);
  const bool stopped = monitor.wait_exit(o.stop_timeout_s) && (!pair || checker.wait_exit(o.stop_timeout_s));
  recorder.stop();
  if (writer != nullptr) {
    if (const std::string e = writer->commit(); !e.empty()) return finish_with_error("run_live: recording: " + e);
    WholeLog recorded = load_whole_log(o.record_log, kMaxWholeOutputFrames, "live recording");
    if (!recorded.ok()) return finish_with_error("run_live: " + recorded.error);
    r.output = std::move(recorded.frames);
  } else {
    r.output = recorder.frames(base, input.front().iface);
  }
  if (!stopped) {
    return finish_with_error(
        fmt::format("derail monitor did not stop within {} s of SIGINT (killed)", o.stop_timeout_s));
  }
  r.monitor_log = monitor.log();
  r.monitor_exit_status = monitor.exit_status();
  r.checker_log = checker.log();
  r.checker_exit_status = pair ? checker.exit_status() : 0;
  if (const std::size_t at = r.monitor_log.find("derail monitor: stopped after"); at != std::string::npos) {
    r.monitor_summary = r.monitor_log.substr(at);
  }
  r.recorder_queue_drops = recorder.counts().queue_drops;
  r.dds_rejected_input_frames = o.dds_inputs ? feeder.plan().rejected_input_frames : 0;
  if (exited_early) {
    r.error = fmt::format("derail monitor exited (status {}) before the end of the run (--seconds {:.3f} too short?)",
                          r.monitor_exit_status, monitor_s);
  } else if (r.monitor_exit_status != 0) {
    r.error = fmt::format("derail monitor exited with status {} after SIGINT", r.monitor_exit_status);
  } else if (r.checker_exit_status != 0) {
    r.error = fmt::format("the pair's checker exited with status {} after SIGINT; its output:\n{}",
                          r.checker_exit_status, r.checker_log);
  } else if (report.action_failures > 0) {
    r.error = "run_live: " + report.first_error;
  } else if (r.recorder_queue_drops > 0) {
    r.error = fmt::format("run_live: the recorder lost {} output frames in its socket queue", r.recorder_queue_drops);
  }
  r.ok = r.error.empty();
  return r;
}

}  // namespace derail::hil
