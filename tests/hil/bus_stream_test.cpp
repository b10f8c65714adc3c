// The streamed replay and the recording written as it comes, without a bus: the replayer sends to
// a stand-in transmitter that keeps every frame with the time it was scheduled for, the
// recording writer is fed received frames directly. Compared with the whole-log paths they
// replace (BusReplayer::replay of a loaded log, BusRecorder::frames written whole).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "derail/hil/bus_recorder.hpp"
#include "derail/hil/bus_replayer.hpp"
#include "derail/hil/replay_command.hpp"
#include "derail/hil/replay_timing.hpp"
#include "derail/hil/whole_log.hpp"
#include "hil/replay_command_support.hpp"

namespace derail::hil {
namespace {

using candump::FrameKind;
using candump::LoggedFrame;

constexpr std::int64_t kUs = 1'000;
constexpr std::int64_t kLogT0 = 1'700'000'000'000'000'000;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "bus_stream_" + std::to_string(::getpid()) + "_" + name;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

candump::InterfaceName name(const char* n) {
  candump::InterfaceName i;
  i.assign(n);
  return i;
}

// A mixed log of `count` frames 10 µs apart: standard, extended, remote and error frames, every
// 50th instant holding three frames, and a CAN FD frame now and then (skipped by the replayer).
std::vector<LoggedFrame> mixed_log(std::size_t count) {
  std::vector<LoggedFrame> log;
  std::int64_t t = kLogT0;
  for (std::size_t k = 0; k < count; ++k) {
    LoggedFrame f;
    if (k % 50 != 1 && k % 50 != 2) t += 10 * kUs;  // frames k%50 == 0, 1, 2 at one instant
    f.time_ns = t;
    f.iface = name("can3");
    f.len = static_cast<std::uint8_t>(k % 9);
    for (std::uint8_t b = 0; b < f.len; ++b) f.data[b] = static_cast<std::uint8_t>(k * 7 + b);
    switch (k % 11) {
      case 3:
        f.extended = true;
        f.id = 0x1ABCDE00U + static_cast<std::uint32_t>(k % 256);
        break;
      case 5:
        f.kind = FrameKind::remote;
        f.id = 0x321;
        f.data = {};
        break;
      case 7:
        f.kind = FrameKind::error;
        f.id = 0x4;
        f.len = 8;
        break;
      case 9:
        if (k % 3 == 0) {
          f.fd = true;
          f.id = 0x555;
          f.len = 12;
          break;
        }
        [[fallthrough]];
      default: f.id = 0x100 + static_cast<std::uint32_t>(k % 0x200); break;
    }
    log.push_back(f);
  }
  return log;
}

// Keeps every frame sent with its scheduled offset from the start.
class KeepingTransmitter final : public CanTransmitter {
 public:
  struct Sent {
    can_frame frame;
    std::int64_t scheduled_offset_ns;
    bool operator==(const Sent& o) const {
      return std::memcmp(&frame, &o.frame, sizeof frame) == 0 && scheduled_offset_ns == o.scheduled_offset_ns;
    }
  };
  explicit KeepingTransmitter(std::int64_t start_ns) : start_ns_(start_ns) {}
  int send(const can_frame* const* frames, const std::int64_t* due, std::size_t count) override {
    for (std::size_t m = 0; m < count; ++m) sent.push_back({*frames[m], due[m] - start_ns_});
    return static_cast<int>(count);
  }
  int set_up(bool) override { return 0; }
  std::vector<Sent> sent;

 private:
  std::int64_t start_ns_;
};

ReplayTimeBase soon(std::int64_t t0) { return time_base_starting_in(1'000'000, t0); }

std::vector<KeepingTransmitter::Sent> whole_replay(const std::vector<LoggedFrame>& log, std::size_t loops,
                                                   ReplayReport& rep) {
  const ReplayTimeBase base = soon(log.front().time_ns);
  KeepingTransmitter tx(base.start_monotonic_ns);
  BusReplayer replayer;
  replayer.use_transmitter(&tx);
  ReplayOptions o;
  o.loops = loops;
  rep = replayer.replay(log, {}, base, o);
  return tx.sent;
}

std::vector<KeepingTransmitter::Sent> streamed_replay(const std::string& path, std::size_t loops, std::size_t block,
                                                      ReplayReport& rep, LogSpan& span) {
  LogBlockSource::OpenResult opened = LogBlockSource::open(path);
  EXPECT_TRUE(opened.ok()) << opened.error;
  if (!opened.ok()) return {};
  EXPECT_TRUE(opened.source->scan(span)) << opened.source->error();
  const ReplayTimeBase base = soon(span.first_ns);
  KeepingTransmitter tx(base.start_monotonic_ns);
  BusReplayer replayer;
  replayer.use_transmitter(&tx);
  ReplayOptions o;
  o.loops = loops;
  o.block_frames = block;
  rep = replayer.replay(*opened.source, span, base, o);
  EXPECT_FALSE(opened.source->failed()) << opened.source->error();
  EXPECT_EQ(opened.source->frames_read(), span.frames * loops);
  return tx.sent;
}

TEST(StreamedReplay, BlocksOfAnySizeSendTheWholeLogsFramesAtItsScheduledTimesLoopAfterLoop) {
  const std::vector<LoggedFrame> log = mixed_log(3000);  // 30 ms of log
  const std::string path = temp("mixed.log");
  ASSERT_TRUE(candump::write_log_atomically(path, log).ok());
  const candump::LoadedLog loaded = candump::load_log(path);
  ASSERT_TRUE(loaded.ok()) << loaded.first_error();
  ReplayReport whole_rep;
  const auto whole = whole_replay(loaded.frames, 3, whole_rep);
  ASSERT_GT(whole.size(), 8000U);
  for (const std::size_t block : {2UL, 7UL, 64UL, 4096UL}) {
    ReplayReport rep;
    LogSpan span;
    const auto streamed = streamed_replay(path, 3, block, rep, span);
    EXPECT_EQ(span.frames, log.size());
    EXPECT_EQ(span.iface, name("can3"));
    ASSERT_EQ(streamed.size(), whole.size()) << "block " << block;
    for (std::size_t k = 0; k < whole.size(); ++k) {
      ASSERT_TRUE(streamed[k] == whole[k])
          << "block " << block << ", frame " << k << ": scheduled at " << streamed[k].scheduled_offset_ns
          << " ns, whole " << whole[k].scheduled_offset_ns << " ns";
    }
    EXPECT_EQ(rep.skipped_fd_frames, whole_rep.skipped_fd_frames);
    EXPECT_GT(rep.skipped_fd_frames, 0U);
    EXPECT_EQ(rep.timing.frames_sent, whole_rep.timing.frames_sent);
    EXPECT_EQ(rep.timing.send_failures, 0U);
  }
}

TEST(StreamedReplay, AnOutOfOrderLogIsRefusedAtTheScanNamingTheLineAndAnOverlongGapIsShortened) {
  const std::string path = temp("backwards.log");
  std::ofstream(path) << "(1700000000.000000) can0 110#00\n(1700000000.010000) can0 110#01\n"
                         "(1700000000.005000) can0 110#02\n";
  LogBlockSource::OpenResult opened = LogBlockSource::open(path);
  ASSERT_TRUE(opened.ok()) << opened.error;
  LogSpan span;
  EXPECT_FALSE(opened.source->scan(span));
  EXPECT_EQ(opened.source->error(),
            "line 3: " + std::string(candump::to_string(candump::LineError::time_goes_backwards)));

  const std::string gap = temp("gap.log");
  std::ofstream(gap) << "(1700000000.000000) can0 110#00\n(1700090000.000000) can0 110#01\n";  // 25 h later
  LogBlockSource::OpenResult g = LogBlockSource::open(gap);
  ASSERT_TRUE(g.ok()) << g.error;
  ASSERT_TRUE(g.source->scan(span)) << g.source->error();
  EXPECT_EQ(span.last_ns - span.first_ns, candump::kDefaultMaxGap_ns);
  EXPECT_EQ(span.clock.gaps_shortened, 1U);
  EXPECT_EQ(span.clock.first_gap_line, 2U);
}

TEST(StreamedReplay, TheCommandRefusesABackwardTimestampWithStatus2AsDerailReplayWordsIt) {
  const std::string path = temp("command_backwards.log");
  std::ofstream(path) << "(1700000000.000000) can0 110#00\n(1699999999.000000) can0 110#01\n";
  ReplayCommandOptions o;
  o.input_log = path;
  int status = 0;
  const std::string err = run_and_capture_err(o, status);
  EXPECT_EQ(status, 2);
  EXPECT_EQ(err, "derail-hil replay: " + path +
                     ": line 2: " + std::string(candump::to_string(candump::LineError::time_goes_backwards)) + "\n");
}

TEST(StreamedReplay, TheCommandRefusesARecordingOntoItsInputALinkOrADirectoryWithStatus2BeforeTheBus) {
  const std::string path = temp("command_input.log");
  std::ofstream(path) << "(1700000000.000000) can0 110#00\n";
  const std::string link = temp("command_link.log");
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink(path.c_str(), link.c_str()), 0);
  for (const std::string& target : {path, link, ::testing::TempDir()}) {
    ReplayCommandOptions o;
    o.input_log = path;
    o.iface = "derail-no-such-can9";  // never reached
    o.record_log = target;
    int status = 0;
    const std::string err = run_and_capture_err(o, status);
    EXPECT_EQ(status, 2) << target << ": " << err;
    EXPECT_NE(err.find("--record " + target + ": "), std::string::npos) << err;
    EXPECT_NE(err.find("refused"), std::string::npos) << err;
  }
  EXPECT_EQ(read_text(path), "(1700000000.000000) can0 110#00\n");
}

TEST(StreamedReplay, TheDurationOfAReplayIsItsLogsSpanEveryLoopTheLeadAndTheRecordingsExtra) {
  const std::string path = temp("duration.log");
  // 3 frames over 2 s, the second gap 25 h: shortened to 1 h by the clock rule.
  std::ofstream(path) << "(1700000000.000000) can0 110#00\n(1700000002.000000) can0 110#01\n"
                         "(1700090002.000000) can0 110#02\n";
  ReplayCommandOptions o;
  o.input_log = path;
  o.lead_s = 0.5;
  EXPECT_NEAR(replay_duration_s(o), 3602.5, 1e-6);
  o.loops = 3;  // each loop one span (3602 s) plus one mean interval (1801 s) after the last
  o.record_log = temp("duration.rec.log");
  o.record_extra_s = 2.0;
  EXPECT_NEAR(replay_duration_s(o), 2 * (3602.0 + 1801.0) + 3602.0 + 0.5 + 2.0, 1e-6);
  o.input_log = "/nonexistent/derail-hil-duration.log";
  EXPECT_EQ(replay_duration_s(o), 0.0);
}

// ---- the timing histogram ----

TEST(TimingHistogram, PercentilesAreTheNearestRankWithinHalfABinAndTheMaxIsExact) {
  std::mt19937_64 rng(7);
  std::vector<std::int64_t> errors;
  TimingHistogram h;
  for (int k = 0; k < 20000; ++k) {
    // Mostly tens of µs, a tail to tens of ms, a few seconds-long stalls.
    const std::int64_t e = k % 1000 == 0 ? static_cast<std::int64_t>(rng() % 3'000'000'000ULL)
                           : k % 50 == 0 ? static_cast<std::int64_t>(rng() % 40'000'000ULL)
                                         : static_cast<std::int64_t>(rng() % 80'000ULL);
    errors.push_back(e);
    h.add(e);
  }
  ReplayTiming exact, binned;
  summarise_timing_errors(errors, exact);  // sorts
  h.summarise(binned);
  EXPECT_EQ(h.count(), errors.size());
  EXPECT_EQ(binned.max_us, exact.max_us);
  for (const double p : {0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    const double want_ns = static_cast<double>(nearest_rank(errors, p));
    const double got_ns = h.percentile_ns(p);
    const double tolerance_ns = want_ns < 1e6 ? 500.0 : 0.005 * want_ns + 1.0;
    EXPECT_NEAR(got_ns, want_ns, tolerance_ns) << "p" << p;
  }
  EXPECT_NEAR(binned.p50_us, exact.p50_us, 0.5);
  EXPECT_NEAR(binned.p99_us, exact.p99_us, 0.005 * exact.p99_us + 0.001);
}

TEST(TimingHistogram, BinsCoverEveryValueInOrderAndItsSizeIsFixed) {
  std::size_t last = 0;
  for (std::int64_t ns = 0; ns < 2'000'000'000'000LL; ns = ns < 2'000'000 ? ns + 997 : ns * 11 / 10) {
    const std::size_t b = TimingHistogram::bin_of(ns);
    ASSERT_GE(b, last) << ns;
    ASSERT_LT(b, TimingHistogram::kBins) << ns;
    // The bin's midpoint is within half a bin (1 µs, or 1 % of the value) of it, up to 1000 s.
    if (ns < 1'000'000'000'000LL) {
      const double tolerance = ns < 1'000'000 ? 500.0 : 0.005 * static_cast<double>(ns) + 500.0;
      ASSERT_NEAR(TimingHistogram::midpoint_ns(b), static_cast<double>(ns), tolerance) << ns;
    }
    last = b;
  }
  EXPECT_EQ(TimingHistogram::bin_of(-5), 0U);
  EXPECT_EQ(TimingHistogram::bin_of(INT64_MAX), TimingHistogram::kBins - 1);
  EXPECT_LT(sizeof(TimingHistogram), 52U * 1024U);
  TimingHistogram none;
  ReplayTiming t;
  none.summarise(t);
  EXPECT_EQ(t.p50_us, 0.0);
  EXPECT_EQ(t.max_us, 0.0);
}

// ---- the recording written as it comes ----

std::vector<socketcan::RawFrame> received(std::size_t count, std::int64_t first_rx_ns) {
  std::vector<socketcan::RawFrame> raw;
  for (std::size_t k = 0; k < count; ++k) {
    socketcan::RawFrame r;
    r.rx_time_ns = first_rx_ns + static_cast<std::int64_t>(k) * 137 * kUs;
    r.dlc = static_cast<std::uint8_t>(k % 9);
    for (std::size_t b = 0; b < 8; ++b) r.data[b] = b < r.dlc ? static_cast<std::uint8_t>(k + b) : 0;
    switch (k % 5) {
      case 1: r.id = 0x0ABCDE12U | socketcan::kExtendedIdFlag; break;
      case 2: r.id = 0x230 | socketcan::kRemoteFlag; break;
      case 3:
        r.error_frame = true;
        r.id = 0x40;
        r.dlc = 8;
        break;
      default: r.id = 0x210 + static_cast<std::uint32_t>(k % 32); break;
    }
    raw.push_back(r);
  }
  return raw;
}

TEST(RecordWriter, WritesTheSameFileAsTheInMemoryRecordingWrittenWhole) {
  // The base: the replay starts at realtime R standing for log time kLogT0; the first frames
  // were received before log time 0 (left out, counted), the rest after.
  const ReplayTimeBase base{1'000'000'000, 1'800'000'000'000'000'000, 200'000'000};  // t_0 = 0.2 s
  const std::vector<socketcan::RawFrame> raw = received(5000, base.start_realtime_ns - 300'000'000);
  std::uint64_t left_out = 0;
  const std::vector<LoggedFrame> in_memory = recorded_frames(raw, base, name("can3"), &left_out);
  ASSERT_GT(left_out, 0U);
  const candump::FormattedLog whole = candump::format_log(in_memory);
  ASSERT_TRUE(whole.ok()) << whole.error;

  const std::string path = temp("recording.log");
  RecordWriter::OpenResult w = RecordWriter::create(path, base, name("can3"));
  ASSERT_TRUE(w.ok()) << w.error;
  // Handed over as a recorder thread does: drains of any size.
  std::size_t at = 0;
  for (std::size_t n = 1; at < raw.size(); n = n * 3 + 1) {
    const std::size_t take = std::min(n, raw.size() - at);
    w.writer->take(std::span(raw).subspan(at, take));
    at += take;
  }
  EXPECT_FALSE(exists(path)) << "written to a temporary until commit";
  ASSERT_EQ(w.writer->commit(), "");
  EXPECT_EQ(w.writer->frames_written(), in_memory.size());
  EXPECT_EQ(w.writer->left_out(), left_out);
  EXPECT_EQ(read_text(path), whole.text);
}

TEST(RecordWriter, ARecordingNotCommittedLeavesNoFileAndTheOldOneUntouched) {
  const ReplayTimeBase base{0, 1'800'000'000'000'000'000, 0};
  const std::string path = temp("not_committed.log");
  std::ofstream(path) << "old\n";
  {
    RecordWriter::OpenResult w = RecordWriter::create(path, base, name("can0"));
    ASSERT_TRUE(w.ok()) << w.error;
    w.writer->take(received(3000, base.start_realtime_ns));  // several blocks written
  }
  EXPECT_EQ(read_text(path), "old\n");
  const std::string dir = path.substr(0, path.rfind('/'));
  const std::string stem = path.substr(path.rfind('/') + 1) + ".tmp.";
  std::FILE* ls = ::popen(("ls -a " + dir).c_str(), "r");
  ASSERT_NE(ls, nullptr);
  char line[512];
  while (std::fgets(line, sizeof line, ls) != nullptr)
    EXPECT_EQ(std::string(line).find(stem), std::string::npos) << line;
  ::pclose(ls);
}

TEST(RecordWriter, RefusesALinkADirectoryAndAnInputAndFailsOnAFullDeviceNamingIt) {
  const ReplayTimeBase base{0, 1'800'000'000'000'000'000, 0};
  const std::string file = temp("target.log");
  std::ofstream(file) << "kept\n";
  const std::string link = temp("target_link.log");
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink(file.c_str(), link.c_str()), 0);
  EXPECT_FALSE(RecordWriter::create(link, base, name("can0")).ok());
  EXPECT_FALSE(RecordWriter::create(::testing::TempDir(), base, name("can0")).ok());
  const RecordWriter::OpenResult input = RecordWriter::create(file, base, name("can0"), {file});
  ASSERT_FALSE(input.ok());
  EXPECT_NE(input.error.find("input"), std::string::npos) << input.error;
  EXPECT_EQ(read_text(file), "kept\n");
  struct stat st {};
  if (::stat("/dev/full", &st) == 0) {
    RecordWriter::OpenResult full = RecordWriter::create("/dev/full", base, name("can0"));
    ASSERT_TRUE(full.ok()) << full.error;  // a device: written through
    full.writer->take(received(10, base.start_realtime_ns));
    const std::string e = full.writer->commit();
    EXPECT_NE(e.find("/dev/full"), std::string::npos) << e;
  }
}

TEST(StreamingLogWriterTargets, ALinkOrADirectoryIsRefusedAndADeviceWrittenThrough) {
  const std::string file = temp("streaming_target.log");
  std::ofstream(file) << "kept\n";
  const std::string link = temp("streaming_link.log");
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink(file.c_str(), link.c_str()), 0);
  const auto through_link = candump::StreamingLogWriter::open(link);
  ASSERT_FALSE(through_link.ok());
  EXPECT_NE(through_link.error.find(link), std::string::npos) << through_link.error;
  EXPECT_FALSE(candump::StreamingLogWriter::open(::testing::TempDir()).ok());
  EXPECT_EQ(read_text(file), "kept\n");
  auto null = candump::StreamingLogWriter::open("/dev/null");
  ASSERT_TRUE(null.ok()) << null.error;
  LoggedFrame f;
  f.time_ns = kLogT0;
  f.iface = name("can0");
  f.id = 0x123;
  EXPECT_TRUE(null.writer->write(f).ok());
  EXPECT_TRUE(null.writer->close().ok());
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));  // still the device
}

// ---- logs held whole, bounded ----

TEST(WholeLog, ALogOverItsLimitIsRefusedNamingTheFileAndTheLimit) {
  const std::string path = temp("eleven.log");
  ASSERT_TRUE(candump::write_log_atomically(path, mixed_log(11)).ok());
  const WholeLog at_limit = load_whole_log(path, 11, "test log");
  ASSERT_TRUE(at_limit.ok()) << at_limit.error;
  EXPECT_EQ(at_limit.frames.size(), 11U);
  const WholeLog over = load_whole_log(path, 10, "test log");
  EXPECT_FALSE(over.ok());
  EXPECT_TRUE(over.frames.empty());
  EXPECT_EQ(over.error.rfind(path + ": more than 10 frames", 0), 0U) << over.error;

  const std::string bad = temp("bad.log");
  std::ofstream(bad) << "(1700000000.000000) can0 110#00\n(1700000000.100000) can0 110#0\n";
  const WholeLog b = load_whole_log(bad, 10, "test log");
  EXPECT_EQ(b.error, bad + ": line 2: " + std::string(candump::to_string(candump::LineError::data_odd_digits)));
}

}  // namespace
}  // namespace derail::hil
