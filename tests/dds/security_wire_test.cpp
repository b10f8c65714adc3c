// On the wire: with the secured domain configuration, neither the input nor the outputs nor
// the discovery data travel in clear. The loopback traffic of this test's own domain (its UDP
// port range only, capture filter) is captured with tcpdump while an input publisher feeds
// this process (playing the monitor) and a read-only client takes its status; known values are
// then looked for in the capture, byte for byte:
//   - the input's speed (a double no real input would carry),
//   - the status's Y/Q (likewise),
//   - the type name "derail::TrackInput" (carried by discovery).
// An unsecured control run, same programs, same capture, must show all three, so the secured
// run's absence of them means something; both runs must have carried data.
// Capturing needs CAP_NET_RAW: the test runs as root (CI does) and is skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "dds_security_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/domain_config.hpp"
#include "derail/dds/domain_security.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/writer.hpp"

namespace derail::dds {
namespace {

using std::chrono::milliseconds;
namespace fs = std::filesystem;

constexpr double kInputMarker = 287.654321;    // km/h: the publisher's speed
constexpr double kOutputMarker = 0.987654321;  // the monitor's dq_max
constexpr std::string_view kTypeName = "derail::TrackInput";

// Cyclone's default port mapping: base 7400, 250 ports per domain id (participant indices,
// discovery and data, unicast and multicast all fall in them).
std::uint32_t first_port(std::uint32_t domain_id) { return 7400 + 250 * domain_id; }

std::vector<unsigned char> bytes_of(double value) {
  std::vector<unsigned char> b(sizeof value);
  std::memcpy(b.data(), &value, sizeof value);  // CDR little endian = host order here
  return b;
}

bool holds(const std::vector<unsigned char>& haystack, const std::vector<unsigned char>& needle) {
  return std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end()) != haystack.end();
}

// Records in a classic pcap file (24-byte header, then 16-byte record headers).
std::size_t pcap_records(const std::vector<unsigned char>& pcap) {
  std::size_t n = 0;
  for (std::size_t at = 24; at + 16 <= pcap.size(); ++n) {
    std::uint32_t incl = 0;
    std::memcpy(&incl, pcap.data() + at + 8, sizeof incl);
    at += 16 + incl;
  }
  return n;
}

struct WireRun {
  bool captured = false;
  std::string why_not;
  std::size_t packets = 0;
  std::size_t inputs_taken = 0;      // by this process (the monitor)
  std::size_t outputs_received = 0;  // by the read-only client
  bool input_marker = false;
  bool output_marker = false;
  bool type_name = false;
};

std::string work_file(const std::string& name) {
  return (fs::path(::testing::TempDir()) / ("derail_wire_" + std::to_string(getpid()) + "_" + name)).string();
}

WireRun run(bool secured, std::uint32_t id) {
  WireRun w;
  const std::string label = secured ? "secured" : "plain";
  const std::string tag = test::test_discovery_tag("wire-" + label);
  const std::string pcap = work_file(label + ".pcap");
  const std::string filter =
      "udp and portrange " + std::to_string(first_port(id)) + "-" + std::to_string(first_port(id) + 249);
  test::ChildProcess tcpdump;
  if (!tcpdump.start({"tcpdump", "-i", "lo", "-n", "-U", "-s", "0", "-w", pcap, filter},
                     work_file(label + "_tcpdump.log"))) {
    w.why_not = "tcpdump could not be started";
    return w;
  }
  if (!test::wait_until([&] { return tcpdump.log().find("listening on") != std::string::npos || !tcpdump.running(); },
                        milliseconds(10000)) ||
      tcpdump.log().find("listening on") == std::string::npos) {
    w.why_not = "tcpdump did not start capturing: " + tcpdump.log();
    return w;
  }
  {
    Domain domain;
    std::string xml = loopback_domain_config_xml(id, tag);
    if (secured) {
      const SecuredConfig config =
          secured_loopback_domain_config_xml(id, security_files(test::pki_dir(), "monitor"), tag);
      EXPECT_EQ(config.status, DdsStatus::ok) << config.error;
      xml = config.xml;
    }
    EXPECT_EQ(domain.open(id, xml), DdsStatus::ok) << domain.error();
    EXPECT_EQ(domain.security_enabled(), secured);
    Participant participant;
    Reader<TrackInput> inputs;
    Writer<DerailmentStatus> status;
    EXPECT_EQ(participant.open(domain), DdsStatus::ok);
    EXPECT_EQ(inputs.open(participant), DdsStatus::ok);
    EXPECT_EQ(status.open(participant), DdsStatus::ok);
    test::ChildProcess publisher;
    test::ChildProcess client;
    EXPECT_TRUE(publisher.start(test::peer_args("publish-input", id, tag, secured ? "publisher" : "",
                                                {"--seconds", "4", "--speed", std::to_string(kInputMarker)}),
                                work_file(label + "_publisher.log")));
    EXPECT_TRUE(client.start(test::peer_args("read-outputs", id, tag, secured ? "readonly" : "", {"--seconds", "4"}),
                             work_file(label + "_client.log")));
    DerailmentStatus sample{};
    sample.dq_max = kOutputMarker;
    std::array<TrackInput, 16> got{};
    const auto end = std::chrono::steady_clock::now() + milliseconds(4500);
    for (std::uint32_t n = 0; std::chrono::steady_clock::now() < end; ++n) {
      const TakeResult t = inputs.take(got);
      for (std::size_t i = 0; i < t.count; ++i) {
        EXPECT_EQ(got[i].speed_kmh, kInputMarker);
        ++w.inputs_taken;
      }
      sample.sequence_number = n;
      EXPECT_EQ(status.write(sample), DdsStatus::ok);
      std::this_thread::sleep_for(milliseconds(10));
    }
    publisher.wait();
    client.wait();
    const auto result = test::peer_result(client.log());
    if (result.count("received") != 0) w.outputs_received = std::stoul(result.at("received"));
    EXPECT_EQ(result.count("first_dq") != 0 ? result.at("first_dq") : "", "0.987654321") << client.log();
  }  // the domain closes: its goodbyes are in the capture too
  std::this_thread::sleep_for(milliseconds(300));
  tcpdump.signal(SIGINT);
  tcpdump.wait(milliseconds(10000));
  std::ifstream in(pcap, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(pcap);
  w.captured = bytes.size() > 24;
  w.packets = pcap_records(bytes);
  w.input_marker = holds(bytes, bytes_of(kInputMarker));
  w.output_marker = holds(bytes, bytes_of(kOutputMarker));
  w.type_name = holds(bytes, std::vector<unsigned char>(kTypeName.begin(), kTypeName.end()));
  return w;
}

TEST(SecuredWire, InputsOutputsAndDiscoveryAreEncryptedOnTheWire) {
  if (::geteuid() != 0) GTEST_SKIP() << "capturing loopback traffic needs CAP_NET_RAW: run as root (CI does)";
  if (::access("/usr/bin/tcpdump", X_OK) != 0 && ::access("/usr/sbin/tcpdump", X_OK) != 0) {
    GTEST_FAIL() << "tcpdump missing: install the Debian package tcpdump (scripts/extra-packages.txt)";
  }
  const std::uint32_t id = test::test_domain_id();

  const WireRun plain = run(false, id);
  ASSERT_TRUE(plain.captured) << plain.why_not;
  RecordProperty("plain_packets", static_cast<int>(plain.packets));
  EXPECT_GT(plain.inputs_taken, 100U);
  EXPECT_GT(plain.outputs_received, 100U);
  // The control: in clear, all three are there to be found.
  EXPECT_TRUE(plain.input_marker);
  EXPECT_TRUE(plain.output_marker);
  EXPECT_TRUE(plain.type_name);

  const WireRun secured = run(true, id);
  ASSERT_TRUE(secured.captured) << secured.why_not;
  RecordProperty("secured_packets", static_cast<int>(secured.packets));
  // Data flowed, and was captured ...
  EXPECT_GT(secured.inputs_taken, 100U);
  EXPECT_GT(secured.outputs_received, 100U);
  EXPECT_GT(secured.packets, 400U);
  // ... but none of it in clear.
  EXPECT_FALSE(secured.input_marker);
  EXPECT_FALSE(secured.output_marker);
  EXPECT_FALSE(secured.type_name);
}

}  // namespace
}  // namespace derail::dds
