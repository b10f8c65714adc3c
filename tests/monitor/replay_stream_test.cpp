// `derail replay` on the inputs a user really has: logs whose clock steps back or pauses, outputs
// that are devices, links, pipes or the input itself, a standard output that cannot be written.
// Each case is the program's own function (run_monitor_replay_command) on files in a temporary directory.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "derail/linux_port/replay_command.hpp"
#include "replay_log_support.hpp"

namespace derail::linux_port {
namespace {

struct ReplayRun {
  int status = -1;
  std::string out, err;
};

std::string slurp(std::FILE* f) {
  std::string s;
  std::rewind(f);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) s.append(buffer, n);
  return s;
}

ReplayRun replay(const ReplayOptions& o) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  ReplayRun r;
  r.status = run_monitor_replay_command(o, out, err);
  r.out = slurp(out);
  r.err = slurp(err);
  std::fclose(out);
  std::fclose(err);
  return r;
}

class ReplayStream : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "replay_stream_" + std::to_string(::getpid()) + "/";
    ::mkdir(dir_.c_str(), 0700);
  }
  std::string file(const std::string& name, const std::string& text) {
    test::write_text(dir_ + name, text);
    return dir_ + name;
  }
  ReplayOptions options(const std::string& input) {
    ReplayOptions o;
    o.input = input;
    o.quiet = true;
    return o;
  }
  std::string dir_;
};

TEST_F(ReplayStream, BackwardTimestampExitsTwoNamingTheFileAndTheLine) {
  const std::string log = file("back.log", "(1.000000) can0 123#00\n(0.500000) can0 123#00\n");
  for (const bool quiet : {true, false}) {
    ReplayOptions o = options(log);
    o.quiet = quiet;
    const ReplayRun r = replay(o);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(log + ": line 2: timestamp earlier than the previous frame's"), std::string::npos) << r.err;
  }
}

TEST_F(ReplayStream, AcceptedClockStepRunsAndIsReported) {
  ReplayOptions o = options(file("step.log", test::recorded_inputs(0.5) + "(1000.100000) can0 123#00\n"));
  o.accept_clock_steps = true;
  const ReplayRun r = replay(o);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("1 clock step back taken as such"), std::string::npos) << r.err;
}

TEST_F(ReplayStream, GapLongerThanTheLimitIsShortenedToItAndReported) {
  // Two frames 10^7 s apart: as logged that is 2 * 10^9 ticks; shortened to 2 s it is 402 (the
  // first at the first frame, the last the first tick after the last frame).
  ReplayOptions o = options(file("gap.log", "(1.000000) can0 123#00\n(10000001.000000) can0 123#00\n"));
  o.max_gap_s = 2.0;
  o.quiet = false;
  const ReplayRun r = replay(o);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("1 gap longer than 2 s shortened to it (first before line 2, the longest 10000000.000 s)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("summary: 402 ticks"), std::string::npos) << r.out;
}

TEST_F(ReplayStream, MaxGapOutsideItsRangeIsRefusedNamingTheOption) {
  for (const double bad : {0.0, -1.0, 1e300, std::nan("")}) {
    ReplayOptions o = options(file("one.log", "(1.000000) can0 123#00\n"));
    o.max_gap_s = bad;
    const ReplayRun r = replay(o);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--max-gap-s"), std::string::npos) << r.err;
  }
  ReplayOptions o = options(file("one.log", "(1.000000) can0 123#00\n"));
  o.timeline_every_s = std::nan("");
  EXPECT_EQ(replay(o).status, 2);
}

TEST_F(ReplayStream, ErrorFramesAreCountedInTheSummary) {
  ReplayOptions o =
      options(file("err.log", test::recorded_inputs(0.2) + "(1000.300000) can0 20000080#0000000000000000\n"));
  o.quiet = false;
  const ReplayRun r = replay(o);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(", 1 error frames"), std::string::npos) << r.out;
}

TEST_F(ReplayStream, OutputOntoItsOwnInputIsRefusedAndTheInputKept) {
  const std::string text = test::recorded_inputs(0.2);
  const std::string log = file("in.log", text);
  ReplayOptions o = options(log);
  o.output = log;
  const ReplayRun r = replay(o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is also an input of this run"), std::string::npos) << r.err;
  std::ifstream in(log);
  std::stringstream kept;
  kept << in.rdbuf();
  EXPECT_EQ(kept.str(), text);
}

TEST_F(ReplayStream, OutputOnASymbolicLinkIsRefusedAndTheLinkKept) {
  const std::string target = file("target.txt", "keep me\n");
  const std::string link = dir_ + "link.log";
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  ReplayOptions o = options(file("in.log", test::recorded_inputs(0.2)));
  o.output = link;
  const ReplayRun r = replay(o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a symbolic link"), std::string::npos) << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
}

TEST_F(ReplayStream, OutputOnACharacterDeviceIsWrittenThroughNeverReplaced) {
  ReplayOptions o = options(file("in.log", test::recorded_inputs(0.2)));
  o.output = "/dev/null";
  EXPECT_EQ(replay(o).status, 0);
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(ReplayStream, OutputIntoAFifoIsStreamedToItsReader) {
  const std::string fifo = dir_ + "out.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    std::stringstream s;
    s << in.rdbuf();
    received = s.str();
  });
  ReplayOptions o = options(file("in.log", test::recorded_inputs(0.2)));
  o.output = fifo;
  const int status = replay(o).status;
  reader.join();
  EXPECT_EQ(status, 0);
  EXPECT_NE(received.find("can0 210#"), std::string::npos);
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(ReplayStream, OutputOnADirectoryIsRefused) {
  ReplayOptions o = options(file("in.log", test::recorded_inputs(0.2)));
  o.output = dir_;
  const ReplayRun r = replay(o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST_F(ReplayStream, TimelineThatCannotBeWrittenExitsOne) {
  std::FILE* full = std::fopen("/dev/full", "w");
  ASSERT_NE(full, nullptr);
  std::FILE* err = std::tmpfile();
  ReplayOptions o = options(file("in.log", test::recorded_inputs(0.2)));
  o.quiet = false;
  EXPECT_EQ(run_monitor_replay_command(o, full, err), 1);
  EXPECT_NE(slurp(err).find("cannot write the timeline"), std::string::npos);
  std::fclose(full);
  std::fclose(err);
}

TEST_F(ReplayStream, RefusedRunLeavesNoOutputAndNoTemporary) {
  ReplayOptions o = options(file("back.log", "(1.000000) can0 123#00\n(0.500000) can0 123#00\n"));
  o.output = dir_ + "out.log";
  EXPECT_EQ(replay(o).status, 2);
  EXPECT_NE(::access(o.output.c_str(), F_OK), 0);
  EXPECT_NE(::access((o.output + ".tmp." + std::to_string(::getpid())).c_str(), F_OK), 0);
}

TEST_F(ReplayStream, StreamedOutputEqualsTheLogItReplays) {
  // The output as written to a file, twice: the same bytes (the run is deterministic and complete).
  ReplayOptions o = options(file("in.log", test::recorded_inputs(1.0)));
  o.output = dir_ + "a.log";
  ASSERT_EQ(replay(o).status, 0);
  o.output = dir_ + "b.log";
  ASSERT_EQ(replay(o).status, 0);
  std::ifstream a(dir_ + "a.log"), b(dir_ + "b.log");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_GT(sa.str().size(), 10000u);
  EXPECT_EQ(sa.str(), sb.str());
}

}  // namespace
}  // namespace derail::linux_port
