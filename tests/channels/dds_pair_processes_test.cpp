// A two-channel pair over DDS as two processes: `derail monitor --dds --channel b` (the checker),
// then `--channel a` (the master), on this test's loopback domain (its own Discovery/Tag), fed
// 2.5 s of derail_track_input at 100 Hz by this process; a missing-record limit of 40 ticks. The
// master waits for the checker's reader before its first tick and stops first: its summary says
// the pair agreed, with every record read on DDS; the checker published no outputs, agreed on at
// least 2 s of ticks and then found the master's records missing (the missing-record limit's
// verdict, check_missing) once the master stopped.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../dds/dds_test_support.hpp"
#include "../support/spawned_process.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/writer.hpp"

namespace derail {
namespace {

using std::chrono::milliseconds;

using test::has_line;
using test::Process;
using test::read_text;
using test::spawn;
using test::wait_exit;

// "pair: ...: R records received, S sent, A ticks agreed, VERDICT;"
struct PairLine {
  bool found = false;
  unsigned long received = 0, sent = 0, agreed = 0;
  std::string verdict;
};

PairLine pair_line(const std::string& text) {
  static const std::regex re(R"(pair: [^:]*: (\d+) records received, (\d+) sent, (\d+) ticks agreed, ([^;]*);)");
  std::smatch m;
  PairLine p;
  if (!std::regex_search(text, m, re)) return p;
  p.found = true;
  p.received = std::stoul(m[1]);
  p.sent = std::stoul(m[2]);
  p.agreed = std::stoul(m[3]);
  p.verdict = m[4];
  return p;
}

TEST(DdsPairProcesses, TwoMonitorsOnDdsAgreeOverTheInputsAndTheCheckerFindsTheStoppedMasterMissing) {
  const std::string tag = dds::test::test_discovery_tag("dds_pair_processes");
  const std::string dir = ::testing::TempDir();
  const std::string xml = dir + "derail_dds_pair_" + std::to_string(getpid()) + ".xml";
  {
    std::ofstream f(xml);
    f << dds::loopback_domain_config_xml(0, tag);  // the monitor's domain (0), this test's tag
  }
  dds::Domain domain;
  ASSERT_EQ(domain.open(0, dds::loopback_domain_config_xml(0, tag)), dds::DdsStatus::ok);
  dds::Participant publisher;
  ASSERT_EQ(publisher.open(domain), dds::DdsStatus::ok);
  dds::Writer<dds::TrackInput> writer;
  ASSERT_EQ(writer.open(publisher), dds::DdsStatus::ok);

  const std::string base = dir + "derail_dds_pair_" + std::to_string(getpid());
  // 40 ticks (200 ms) without the other's record: the test machine is loaded (three processes on
  // two cores), and the test judges the records, not the scheduler.
  const std::string config = base + ".toml";
  {
    std::ofstream f(config);
    f << "[pair]\nmax_missing_ticks = 40\n";
  }
  const Process b =
      spawn({DERAIL, "monitor", "--config", config, "--dds", "--dds-config", xml, "--channel", "b", "--seconds", "8"},
            base + ".b.out");
  ASSERT_NE(b.pid, 0);
  ASSERT_TRUE(dds::test::wait_until([&] { return has_line(b.out, "derail monitor: on"); }, milliseconds(10000)));
  const Process a =
      spawn({DERAIL, "monitor", "--config", config, "--dds", "--dds-config", xml, "--channel", "a", "--seconds", "5"},
            base + ".a.out");
  ASSERT_NE(a.pid, 0);
  ASSERT_TRUE(dds::test::wait_until([&] { return has_line(a.out, "derail monitor: on"); }, milliseconds(10000)));
  // Both monitors' input readers matched before the first input: both hear every one.
  ASSERT_TRUE(dds::test::wait_until([&] { return writer.counters().readers_matched == 2; }, milliseconds(5000)));
  // The writer's side of discovery is not the readers': a sample sent before a monitor's reader has
  // matched this writer is lost to that channel (seen under load: an inputs disagreement at the
  // first input). Let the readers' side settle.
  std::this_thread::sleep_for(milliseconds(1000));
  auto next = std::chrono::steady_clock::now();
  for (std::uint32_t n = 0; n < 250; ++n) {
    dds::TrackInput in = dds::test::track_input(n, 230.0);
    in.curvature_per_m = n >= 100 ? 1.0 / 1500.0 : 0.0;
    in.cant_mm = n >= 100 ? 150.0 : 0.0;
    ASSERT_EQ(writer.write(in), dds::DdsStatus::ok);
    next += milliseconds(10);
    std::this_thread::sleep_until(next);
  }
  EXPECT_EQ(wait_exit(a), 0);
  EXPECT_EQ(wait_exit(b), 0);
  const std::string ta = read_text(a.out), tb = read_text(b.out);
  std::printf("%s%s", ta.c_str(), tb.c_str());
  EXPECT_NE(ta.find("channel a (master), records on DDS (the checker matched after"), std::string::npos);
  EXPECT_NE(tb.find("channel b (checker), records on DDS"), std::string::npos);
  // The checker tells the train nothing on DDS (as on CAN): the master alone publishes outputs.
  EXPECT_NE(tb.find("published 0 status, 0 alerts, 0 health"), std::string::npos);
  EXPECT_EQ(ta.find("published 0 status"), std::string::npos);
  const PairLine pa = pair_line(ta), pb = pair_line(tb);
  ASSERT_TRUE(pa.found && pb.found);
  EXPECT_EQ(pa.verdict, "agree");
  EXPECT_GE(pa.agreed, 400U);  // 2 s of ticks
  EXPECT_GE(pb.agreed, 400U);
  // The checker ran every tick the master recorded, then the master was gone.
  EXPECT_EQ(pb.received, pa.sent);
  EXPECT_EQ(pb.verdict.rfind("FAILED: check_missing at tick ", 0), 0U) << pb.verdict;
  std::remove(xml.c_str());
  std::remove(config.c_str());
}

}  // namespace
}  // namespace derail
