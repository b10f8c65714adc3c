// The HIL bus side on a real vcan (through hil/vcan-run: natively, or in user-mode Linux):
// BusReplayer, BusRecorder and run_live against independent tools and the real monitor.
// Labels "hil;vcan" (tests/hil/live.cmake). Never skips: without the bus the binary fails.
// Environment: DERAIL_VCAN_IFACE (default vcan0), DERAIL_HIL_WORK (a scratch directory),
// DERAIL_EXE (the derail executable, for BusLiveMonitor).
// Timing figures inside user-mode Linux are coarse (hil/uml/README.md) and follow the
// host's load: on this 2-core machine, inter-frame timing error p50/p99 0.2/5 ms at load ~6 and
// 5/27 ms at load ~10, with whole-guest stalls of ~100 ms now and then. The tolerances (p50
// 10 ms, p90 50 ms, max 500 ms) hold under that load and still catch a replayer that drifts
// (relative sleeps) or ignores the timing (a 2 s log in a burst); every test prints what it
// measured.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "derail/can/message_codec.hpp"
#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "derail/hil/bus_recorder.hpp"
#include "derail/hil/bus_replayer.hpp"
#include "derail/hil/live_run.hpp"
#include "derail/hil/replay_command.hpp"

namespace derail::hil {
namespace {

using candump::FrameKind;
using candump::LoggedFrame;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kLogT0 = 1'700'000'000'000'137'000;  // like `candump -l` logs: epoch time

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : fallback;
}
std::string iface() { return env_or("DERAIL_VCAN_IFACE", "vcan0"); }
std::string work_dir() {
  const std::string d = env_or("DERAIL_HIL_WORK", "/tmp/derail-hil-bus-live");
  ::mkdir(d.c_str(), 0755);
  return d;
}

candump::InterfaceName name(const char* n) {
  candump::InterfaceName i;
  i.assign(n);
  return i;
}

LoggedFrame data_frame(std::int64_t t, std::uint32_t id, std::initializer_list<std::uint8_t> bytes,
                       bool extended = false) {
  LoggedFrame f;
  f.time_ns = t;
  f.iface = name("can7");  // any interface name: the replayer ignores it (canplayer's vcan0=can7)
  f.id = id;
  f.extended = extended;
  f.len = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), f.data.begin());
  return f;
}

// 2 s of a mixed bus: 100 Hz standard frames, 20 Hz extended, 4 Hz remote, 2 Hz error frames,
// every 100 ms three frames at one instant, and a zero-length frame.
std::vector<LoggedFrame> mixed_log() {
  std::vector<LoggedFrame> log;
  for (int k = 0; k < 200; ++k) {
    const std::int64_t t = kLogT0 + k * 10 * kMs;
    const auto b = static_cast<std::uint8_t>(k);
    log.push_back(data_frame(t, 0x110, {b, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, static_cast<std::uint8_t>(~b)}));
    if (k % 5 == 0) log.push_back(data_frame(t + 3 * kMs, 0x1ABCDEF0, {b, 0xEE}, true));
    if (k % 10 == 0) {
      log.push_back(data_frame(t + 5 * kMs, 0x120, {b}));
      log.push_back(data_frame(t + 5 * kMs, 0x121, {b, b}));
      log.push_back(data_frame(t + 5 * kMs, 0x7FE, {}));
    }
    if (k % 25 == 0) {
      LoggedFrame r = data_frame(t + 7 * kMs, 0x321, {});
      r.kind = FrameKind::remote;
      r.len = 4;
      log.push_back(r);
    }
    if (k % 50 == 25) {
      // CAN_ERR_CRTL, controller: TX warning (linux/can/error.h), as live_faults_vcan_test injects.
      LoggedFrame e = data_frame(t + 8 * kMs, 0x004, {0x00, 0x08, 0, 0, 0, 0, 0, 0});
      e.kind = FrameKind::error;
      log.push_back(e);
    }
  }
  return log;
}

bool same_content(const LoggedFrame& a, const LoggedFrame& b) {
  return a.kind == b.kind && a.id == b.id && a.extended == b.extended && a.len == b.len && a.data == b.data;
}

struct ErrorStats {
  double p50_ms = 0, p90_ms = 0, p99_ms = 0, max_ms = 0;
};
ErrorStats abs_stats_ms(std::vector<double> v) {
  for (double& x : v) x = std::fabs(x);
  std::sort(v.begin(), v.end());
  if (v.empty()) return {};
  const auto at = [&](double p) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
  };
  return {at(0.5), at(0.9), at(0.99), v.back()};
}

// A child process (candump) with its stdout in a file; killed if still running at the end.
class Child {
 public:
  Child(std::vector<std::string> args, const std::string& out_path) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      (void)::prctl(PR_SET_PDEATHSIG, SIGKILL);
      FILE* f = std::fopen(out_path.c_str(), "w");
      if (f == nullptr) ::_exit(126);
      ::dup2(::fileno(f), STDOUT_FILENO);
      ::execvp(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  bool exited() {
    int status = 0;
    return pid_ <= 0 || ::waitpid(pid_, &status, WNOHANG) == pid_;
  }
  int stop() {  // SIGINT, then the exit status
    int status = -1;
    if (pid_ > 0) {
      ::kill(pid_, SIGINT);
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
    }
    return status;
  }

 private:
  pid_t pid_ = -1;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Sends probe frames until the independent candump shows one: then it is surely listening.
void wait_for_candump(Child& candump, const std::string& out_path, std::uint32_t probe_id) {
  socketcan::CanSocket s;
  ASSERT_TRUE(s.open(iface(), {}).ok());
  socketcan::RawFrame probe;
  probe.id = probe_id;
  probe.dlc = 1;
  char needle[16];
  std::snprintf(needle, sizeof needle, " %03X#", probe_id);
  for (int i = 0; i < 400; ++i) {
    (void)s.send(probe);
    ::usleep(50'000);
    if (slurp(out_path).find(needle) != std::string::npos) return;
    if (candump.exited()) break;
  }
  FAIL() << "candump -L " << iface() << " did not show a probe frame within 20 s (or exited)";
}

TEST(BusVcan, ReplayedFramesEqualAnIndependentCandumpInOrderTimingWithin10msP50) {
  const std::vector<LoggedFrame> log = mixed_log();
  const std::string dump_path = work_dir() + "/independent_candump.log";
  // Filter spec ",0:0,#FFFFFFFF": every frame and every error class (candump drops error frames
  // by default, and -e does not go with -L); -L: log format on stdout.
  Child candump({"stdbuf", "-oL", "candump", "-L", iface() + ",0:0,#FFFFFFFF"}, dump_path);
  constexpr std::uint32_t kProbe = 0x7FF;
  wait_for_candump(candump, dump_path, kProbe);
  if (HasFatalFailure()) return;

  BusReplayer replayer;
  ASSERT_TRUE(replayer.open(iface()).ok());
  const ReplayReport rep = replayer.replay(log, {}, time_base_starting_in(100 * kMs, log.front().time_ns));
  // An end marker seen in candump's output: everything before it has been dumped (a fixed
  // wait loses the tail when the guest stalls).
  constexpr std::uint32_t kEndMarker = 0x7FD;
  wait_for_candump(candump, dump_path, kEndMarker);
  if (HasFatalFailure()) return;
  candump.stop();
  EXPECT_EQ(rep.timing.frames_sent, log.size());
  EXPECT_EQ(rep.timing.send_failures, 0U) << rep.first_error;
  std::printf("quiet replay of %zu frames: timing error p50 %.1f us, p99 %.1f us, max %.1f us\n", log.size(),
              rep.timing.p50_us, rep.timing.p99_us, rep.timing.max_us);

  const candump::LoadedLog dumped = candump::load_log(dump_path);
  ASSERT_TRUE(dumped.ok()) << dumped.first_error();
  std::vector<LoggedFrame> got;
  for (const LoggedFrame& f : dumped.frames) {
    if (!(f.kind == FrameKind::data && (f.id == kProbe || f.id == kEndMarker))) got.push_back(f);
  }
  ASSERT_EQ(got.size(), log.size());
  std::size_t error_frames = 0;
  for (std::size_t k = 0; k < log.size(); ++k) {
    ASSERT_TRUE(same_content(got[k], log[k])) << "frame " << k << " differs (id 0x" << std::hex << log[k].id << ")";
    if (got[k].kind == FrameKind::error) ++error_frames;
  }
  EXPECT_EQ(error_frames, 4U);  // arrived as error frames (CAN_ERR_FLAG), not as data
  // Inter-frame timing as candump saw it (kernel receive times) against the log's: each
  // frame's (received - logged) less the median of it (candump's clock has its own origin).
  std::vector<std::int64_t> offsets;
  for (std::size_t k = 0; k < log.size(); ++k) offsets.push_back(got[k].time_ns - log[k].time_ns);
  std::vector<std::int64_t> sorted = offsets;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const std::int64_t median_offset = sorted[sorted.size() / 2];
  std::vector<double> d_ms;
  for (const std::int64_t o : offsets) d_ms.push_back(static_cast<double>(o - median_offset) * 1e-6);
  const ErrorStats e = abs_stats_ms(d_ms);
  std::printf(
      "candump -L vs log, offset from the median offset: |error| p50 %.3f ms, p90 %.3f ms, p99 %.3f ms, max %.3f ms\n",
      e.p50_ms, e.p90_ms, e.p99_ms, e.max_ms);
  // The median checks the schedule (a drifting or bursting replayer fails it); the tail is the
  // host's: inside user-mode Linux on a loaded 2-core machine a stall of 100-300 ms delays every
  // frame due meanwhile (p90 52 ms seen once), so only a bound on the worst case.
  EXPECT_LE(e.p50_ms, 10.0);
  EXPECT_LE(e.max_ms, 500.0);
}

TEST(BusVcan, RecorderSeesEveryFrameInTheInputTimeBaseNeverEarlyAndItsLogRoundTrips) {
  const std::vector<LoggedFrame> log = mixed_log();
  BusRecorder recorder;
  RecorderOptions ro;
  ro.iface = iface();
  ro.all_frames = true;
  ASSERT_TRUE(recorder.start(ro).ok());
  BusReplayer replayer;
  ASSERT_TRUE(replayer.open(iface()).ok());
  const ReplayTimeBase base = time_base_starting_in(100 * kMs, log.front().time_ns);
  const ReplayReport rep = replayer.replay(log, {}, base);
  ::usleep(200'000);
  recorder.stop();
  EXPECT_EQ(rep.timing.send_failures, 0U) << rep.first_error;
  const std::vector<LoggedFrame> rec = recorder.frames(base, log.front().iface);
  ASSERT_EQ(rec.size(), log.size());
  EXPECT_EQ(recorder.counts().queue_drops, 0U);
  std::vector<double> d_ms;
  for (std::size_t k = 0; k < log.size(); ++k) {
    ASSERT_TRUE(same_content(rec[k], log[k])) << "frame " << k;
    EXPECT_EQ(rec[k].iface, log[k].iface);
    // Received after it was due: the replayer never sends early (0.1 ms for reading two clocks).
    EXPECT_GE(rec[k].time_ns, log[k].time_ns - kMs / 10) << "frame " << k << " recorded before it was due";
    d_ms.push_back(static_cast<double>(rec[k].time_ns - log[k].time_ns) * 1e-6);
  }
  const ErrorStats e = abs_stats_ms(d_ms);
  std::printf("recorder, input time base, received - logged: p50 %.3f ms, p90 %.3f ms, p99 %.3f ms, max %.3f ms\n",
              e.p50_ms, e.p90_ms, e.p99_ms, e.max_ms);
  EXPECT_LE(e.p50_ms, 10.0);  // the tail is the host's stalls, as above
  EXPECT_LE(e.max_ms, 500.0);

  // Written as `candump -l` writes (microseconds), read back: the same frames, times truncated.
  const std::string path = work_dir() + "/recorder_roundtrip.log";
  ASSERT_TRUE(candump::write_log_atomically(path, rec).ok());
  const candump::LoadedLog back = candump::load_log(path);
  ASSERT_TRUE(back.ok()) << back.first_error();
  ASSERT_EQ(back.frames.size(), rec.size());
  for (std::size_t k = 0; k < rec.size(); ++k) {
    LoggedFrame expect = rec[k];
    expect.time_ns -= expect.time_ns % 1000;
    EXPECT_EQ(back.frames[k], expect) << "frame " << k;
  }
}

TEST(BusVcan, InterfaceDownForHalfASecondLosesExactlyTheFramesLoggedInIt) {
  std::vector<LoggedFrame> log;
  for (int k = 0; k < 150; ++k) log.push_back(data_frame(kLogT0 + k * 10 * kMs, 0x110, {static_cast<std::uint8_t>(k)}));
  const std::vector<BusAction> actions = {{kLogT0 + 500 * kMs, BusActionKind::iface_down},
                                          {kLogT0 + 1000 * kMs, BusActionKind::iface_up}};
  BusRecorder recorder;
  RecorderOptions ro;
  ro.iface = iface();
  ro.all_frames = true;
  ASSERT_TRUE(recorder.start(ro).ok());
  BusReplayer replayer;
  ASSERT_TRUE(replayer.open(iface()).ok());
  const ReplayTimeBase base = time_base_starting_in(100 * kMs, log.front().time_ns);
  const ReplayReport rep = replayer.replay(log, actions, base);
  ::usleep(200'000);
  recorder.stop();
  EXPECT_EQ(rep.actions_done, 2U) << rep.first_error;
  EXPECT_EQ(rep.timing.send_failures, 50U);  // frames 50..99
  EXPECT_EQ(rep.interface_down_failures, 50U);
  const std::vector<LoggedFrame> rec = recorder.frames(base, log.front().iface);
  ASSERT_EQ(rec.size(), 100U);
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const int expect_k = k < 50 ? static_cast<int>(k) : static_cast<int>(k) + 50;
    EXPECT_EQ(rec[k].data[0], expect_k) << "recorded frame " << k;
  }
}

TEST(BusVcan, Storm10000FramesPerSecondFor2sIsReplayedCompleteAndInOrder) {
  std::vector<LoggedFrame> log;
  for (int k = 0; k < 20'000; ++k) {
    log.push_back(data_frame(kLogT0 + k * 100'000, 0x300 + static_cast<std::uint32_t>(k % 16),
                             {static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k >> 8), 0, 0, 0, 0, 0, 0}));
  }
  BusRecorder recorder;
  RecorderOptions ro;
  ro.iface = iface();
  ro.all_frames = true;
  ASSERT_TRUE(recorder.start(ro).ok());
  BusReplayer replayer;
  ASSERT_TRUE(replayer.open(iface()).ok());
  const ReplayTimeBase base = time_base_starting_in(100 * kMs, log.front().time_ns);
  const ReplayReport rep = replayer.replay(log, {}, base);
  ::usleep(300'000);
  recorder.stop();
  std::printf(
      "storm 10000 frames/s for 2 s: %llu sent, %llu failed, %llu busy retries in %.3f s; timing error p50 %.1f us, "
      "p99 %.1f us, max %.1f us; recorder got %zu, %llu lost in its socket queue\n",
      static_cast<unsigned long long>(rep.timing.frames_sent),
      static_cast<unsigned long long>(rep.timing.send_failures), static_cast<unsigned long long>(rep.busy_retries),
      static_cast<double>(rep.duration_ns) * 1e-9, rep.timing.p50_us, rep.timing.p99_us, rep.timing.max_us,
      recorder.frames(base, log[0].iface).size(), static_cast<unsigned long long>(recorder.counts().queue_drops));
  EXPECT_EQ(rep.timing.frames_sent, 20'000U);
  EXPECT_EQ(rep.timing.send_failures, 0U) << rep.first_error;
  // Kept up: finished within 0.5 s of the last frame's time (2 s), so the storm really was ~10 k/s.
  EXPECT_LE(rep.duration_ns, 2'500 * kMs);
  EXPECT_LE(rep.timing.p50_us, 10'000.0);  // p99/max follow the host load (whole-guest stalls): printed
  const std::vector<LoggedFrame> rec = recorder.frames(base, log[0].iface);
  ASSERT_EQ(rec.size(), log.size());
  for (std::size_t k = 0; k < rec.size(); ++k) ASSERT_TRUE(same_content(rec[k], log[k])) << "frame " << k;
}

TEST(BusVcan, ReplayCommandReplaysALogTwiceAndRecordsItInTheInputTimeBase) {
  std::vector<LoggedFrame> log;
  for (int k = 0; k < 50; ++k) log.push_back(data_frame(kLogT0 + k * 10 * kMs, 0x210, {static_cast<std::uint8_t>(k)}));
  const std::string in_path = work_dir() + "/replay_command_in.log";
  const std::string rec_path = work_dir() + "/replay_command_rec.log";
  ASSERT_TRUE(candump::write_log_atomically(in_path, log).ok());
  ReplayCommandOptions o;
  o.iface = iface();
  o.input_log = in_path;
  o.record_log = rec_path;
  o.loops = 2;
  o.record_extra_s = 0.2;
  ASSERT_EQ(run_bus_replay_command(o, stdout, stderr), 0);
  const candump::LoadedLog rec = candump::load_log(rec_path);
  ASSERT_TRUE(rec.ok()) << rec.first_error();
  ASSERT_EQ(rec.frames.size(), 100U);  // 0x210 is in the monitor-output range recorded by default
  for (std::size_t k = 0; k < rec.frames.size(); ++k) {
    EXPECT_EQ(rec.frames[k].data[0], k % 50) << "frame " << k;
    EXPECT_EQ(rec.frames[k].iface, log[0].iface);
  }
  // Loop 2 starts one log length (0.49 s) plus one mean interval (10 ms) after loop 1.
  const double second_loop_s = static_cast<double>(rec.frames[50].time_ns - kLogT0) * 1e-9;
  EXPECT_NEAR(second_loop_s, 0.50, 0.02);
}

TEST(BusVcan, ReplayCommandStreamsALogOfSeveralBlocksTwiceAndRecordsEveryFrameAsItComes) {
  // 10 000 frames at 5 kHz (2 s; blocks of 4096), every kind the recorder keeps with --record-all.
  std::vector<LoggedFrame> log;
  for (int k = 0; k < 10'000; ++k) {
    const std::int64_t t = kLogT0 + k * 200'000;
    const auto b = static_cast<std::uint8_t>(k);
    LoggedFrame f = k % 7 == 3 ? data_frame(t, 0x1ABCDE00U + static_cast<std::uint32_t>(k % 200), {b, 0x5A}, true)
                               : data_frame(t, 0x200 + static_cast<std::uint32_t>(k % 0x100),
                                            {b, static_cast<std::uint8_t>(k >> 8)});
    if (k % 97 == 5) {
      f = data_frame(t, 0x004, {0x00, 0x08, 0, 0, 0, 0, 0, 0});
      f.kind = FrameKind::error;
    }
    log.push_back(f);
  }
  const std::string in_path = work_dir() + "/replay_streamed_in.log";
  const std::string rec_path = work_dir() + "/replay_streamed_rec.log";
  ::unlink(rec_path.c_str());
  ASSERT_TRUE(candump::write_log_atomically(in_path, log).ok());
  ReplayCommandOptions o;
  o.iface = iface();
  o.input_log = in_path;
  o.record_log = rec_path;
  o.record_all = true;
  o.loops = 2;
  o.record_extra_s = 0.3;
  ASSERT_EQ(run_bus_replay_command(o, stdout, stderr), 0);
  const candump::LoadedLog rec = candump::load_log(rec_path);
  ASSERT_TRUE(rec.ok()) << rec.first_error();
  ASSERT_EQ(rec.frames.size(), 2 * log.size());
  std::vector<double> errors_ms;
  // Loop 2 starts one log length plus one mean interval (0.2 ms) after loop 1.
  const std::int64_t loop_ns = log.back().time_ns - log.front().time_ns + 200'000;
  for (std::size_t k = 0; k < rec.frames.size(); ++k) {
    const LoggedFrame& want = log[k % log.size()];
    ASSERT_TRUE(same_content(rec.frames[k], want)) << "frame " << k;
    EXPECT_EQ(rec.frames[k].iface, log[0].iface);
    const std::int64_t scheduled = want.time_ns + (k < log.size() ? 0 : loop_ns);
    EXPECT_GE(rec.frames[k].time_ns, scheduled - 1'000'000) << "frame " << k << " recorded before it was due";
    errors_ms.push_back(static_cast<double>(rec.frames[k].time_ns - scheduled) * 1e-6);
  }
  const ErrorStats st = abs_stats_ms(errors_ms);
  std::printf(
      "streamed replay + record of 2 x 10 000 frames: receive - scheduled p50 %.3f ms, p90 %.3f ms, max %.3f ms\n",
      st.p50_ms, st.p90_ms, st.max_ms);
  EXPECT_LE(st.p50_ms, 10.0);
  EXPECT_LE(st.p90_ms, 50.0);
}

// ---- run_live against the real monitor ----

std::vector<LoggedFrame> first_seconds_of(const std::string& path, double seconds) {
  const candump::LoadedLog log = candump::load_log(path);
  EXPECT_TRUE(log.ok()) << path << ": " << log.first_error();
  std::vector<LoggedFrame> out;
  for (const LoggedFrame& f : log.frames) {
    if (static_cast<double>(f.time_ns - log.frames.front().time_ns) * 1e-9 <= seconds) out.push_back(f);
  }
  return out;
}

struct StatusAt {
  std::int64_t time_ns;
  std::uint16_t flags;
};

std::vector<StatusAt> statuses(const std::vector<LoggedFrame>& out) {
  std::vector<StatusAt> s;
  for (const LoggedFrame& f : out) {
    if (f.kind != FrameKind::data || f.id != 0x210) continue;
    can::CanFrame cf{f.id, f.len, {}};
    std::copy_n(f.data.begin(), 8, cf.data.begin());
    can::E2eReceiver rx;  // each frame on its own: a lost frame must not reject the next
    can::DerailmentStatus st;
    if (can::decode(cf, rx, st).accepted()) s.push_back({f.time_ns, st.flags});
  }
  return s;
}

// What a run must show, per input path. Inside user-mode Linux the guest is one CPU: with DDS its
// Cyclone threads, ours and the monitor's share it with the 200 Hz loop, which then skips
// periods (measured: 87-134 Hz, median status interval 5.4-8.4 ms at load 7-10; over CAN
// 170-195 Hz, median 5.00 ms).
struct LiveTolerances {
  double fresh_within_ms;    // first input -> first fresh status
  double min_rate_hz;        // statuses per second over the run
  double max_median_gap_ms;  // median status interval at least 5 ms (the period), at most this
};

void check_live_run(bool dds_inputs, const LiveTolerances& tol) {
  const double fresh_within_ms = tol.fresh_within_ms;
  const std::string exe = env_or("DERAIL_EXE", "");
  ASSERT_FALSE(exe.empty()) << "set DERAIL_EXE to the derail executable";
  const std::vector<LoggedFrame> input =
      first_seconds_of(std::string(DERAIL_SOURCE_DIR) + "/tests/golden/replay/straight_cruise_300.in.log", 5.0);
  ASSERT_GT(input.size(), 400U);
  const std::string config = work_dir() + "/monitor_prediction_off.toml";
  std::ofstream(config) << "[prediction]\nenabled = false\n";
  LiveRunOptions o;
  o.iface = iface();
  o.derail_exe = exe;
  o.monitor_config = config;
  o.dds_inputs = dds_inputs;
  o.tail_s = 1.0;
  const LiveRunResult r = run_live(input, {}, o);
  ASSERT_TRUE(r.ok) << r.error << "\nmonitor output:\n" << r.monitor_log;
  EXPECT_EQ(r.monitor_exit_status, 0);
  EXPECT_FALSE(r.monitor_summary.empty()) << r.monitor_log;
  std::printf("%s", r.monitor_log.c_str());
  std::printf("replay (%s): %llu sent, timing error p50 %.1f us, p99 %.1f us, max %.1f us\n",
              dds_inputs ? "DDS" : "CAN", static_cast<unsigned long long>(r.timing.frames_sent), r.timing.p50_us,
              r.timing.p99_us, r.timing.max_us);
  if (dds_inputs) {
    EXPECT_EQ(r.monitor_log.find("dds: 0 inputs taken"), std::string::npos) << "no DDS input reached it";
  }

  const std::int64_t t0 = input.front().time_ns, t_last = input.back().time_ns;
  const std::vector<StatusAt> s = statuses(r.output);
  ASSERT_FALSE(s.empty());
  // ~200 Hz: the monitor's 5 ms period between consecutive statuses (median; UML skips periods
  // under load, counted by the monitor as overruns, not caught up), and a rate floor.
  const auto in_run =
      std::count_if(s.begin(), s.end(), [&](const StatusAt& x) { return x.time_ns >= t0 && x.time_ns < t_last; });
  const double rate_hz = static_cast<double>(in_run) / (static_cast<double>(t_last - t0) * 1e-9);
  std::vector<std::int64_t> gaps;
  for (std::size_t k = 1; k < s.size(); ++k) gaps.push_back(s[k].time_ns - s[k - 1].time_ns);
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
  const double median_gap_ms = static_cast<double>(gaps[gaps.size() / 2]) * 1e-6;
  std::printf("DerailmentStatus at %.1f Hz over the run, median interval %.3f ms; first %.3f s, last %.3f s from t0\n",
              rate_hz, median_gap_ms, static_cast<double>(s.front().time_ns - t0) * 1e-9,
              static_cast<double>(s.back().time_ns - t0) * 1e-9);
  EXPECT_GE(median_gap_ms, 4.9);
  EXPECT_LE(median_gap_ms, tol.max_median_gap_ms);
  EXPECT_GE(rate_hz, tol.min_rate_hz);
  EXPECT_LE(rate_hz, 202.0);
  // The time base: just before t0 the monitor has had no speed for > 100 ms (stale); the first
  // fresh status comes right after t0 (the first VehicleMotion) within the bus latency; after
  // the last speed frame the speed goes stale again after 100 ms.
  using monitor::status_flag::speed_input_stale;
  const auto first_after_t0 = std::find_if(s.begin(), s.end(), [&](const StatusAt& x) { return x.time_ns >= t0; });
  ASSERT_NE(first_after_t0, s.begin()) << "no status before the first input: the monitor should run before t0";
  EXPECT_NE(std::prev(first_after_t0)->flags & speed_input_stale, 0) << "the last status before t0 is not stale";
  const auto fresh =
      std::find_if(first_after_t0, s.end(), [](const StatusAt& x) { return (x.flags & speed_input_stale) == 0; });
  ASSERT_NE(fresh, s.end());
  const double fresh_ms = static_cast<double>(fresh->time_ns - t0) * 1e-6;
  std::int64_t last_speed = t0;
  for (const LoggedFrame& f : input) {
    if (f.id == 0x110) last_speed = f.time_ns;
  }
  const auto stale_again = std::find_if(
      fresh, s.end(), [&](const StatusAt& x) { return x.time_ns > last_speed && (x.flags & speed_input_stale) != 0; });
  ASSERT_NE(stale_again, s.end());
  const double stale_ms = static_cast<double>(stale_again->time_ns - last_speed) * 1e-6;
  std::printf("speed fresh %.2f ms after t0; stale again %.2f ms after the last speed frame\n", fresh_ms, stale_ms);
  EXPECT_GE(fresh_ms, 0.0);
  EXPECT_LE(fresh_ms, fresh_within_ms);
  EXPECT_GE(stale_ms, 95.0);
  EXPECT_LE(stale_ms, 100.0 + fresh_within_ms);
  // The run goes on for the tail after the last frame, then stops.
  EXPECT_GE(s.back().time_ns - t_last, 800 * kMs);
  EXPECT_LE(s.back().time_ns - t_last, 3'000 * kMs);
}

TEST(BusLiveMonitor, RunLiveOverCanGivesStatusAt200HzInTheInputTimeBase) { check_live_run(false, {30.0, 150.0, 5.5}); }
TEST(BusLiveMonitor, RunLiveOverDdsFeedsTheMonitorAndGivesStatusInTheInputTimeBase) {
  check_live_run(true, {150.0, 50.0, 20.0});
}

}  // namespace
}  // namespace derail::hil
