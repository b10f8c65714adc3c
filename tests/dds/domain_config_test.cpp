// The domain configuration: loopback only, multicast off, independent of the environment, and
// clear errors for a bad --dds-config FILE.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/domain_config.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/writer.hpp"

namespace derail::dds {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::filesystem::path temp_file(const std::string& name, const std::string& contents) {
  const auto path = std::filesystem::temp_directory_path() / ("derail_dds_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(path) << contents;
  return path;
}

TEST(DomainConfig, LoopbackXmlNamesLoopbackAndDisablesMulticast) {
  const std::string xml = loopback_domain_config_xml(42);
  EXPECT_TRUE(contains(xml, "<Domain Id=\"42\">"));
  EXPECT_TRUE(contains(xml, "<NetworkInterface name=\"lo\"/>"));
  EXPECT_TRUE(contains(xml, "<AllowMulticast>false</AllowMulticast>"));
  EXPECT_TRUE(contains(xml, "<Peer Address=\"127.0.0.1\"/>"));
  EXPECT_TRUE(contains(xml, "<ParticipantIndex>auto</ParticipantIndex>"));
  EXPECT_TRUE(contains(xml, "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>"));
  EXPECT_TRUE(contains(xml, "<SharedMemory><Enable>false</Enable></SharedMemory>"));
  EXPECT_FALSE(contains(xml, "<Tag>"));
  // Nothing an environment variable could expand into.
  EXPECT_FALSE(contains(xml, "${"));
}

TEST(DomainConfig, DiscoveryTagIsSanitised) {
  const std::string xml = loopback_domain_config_xml(1, "run-7</Tag><x>");
  EXPECT_TRUE(contains(xml, "<Tag>run-7Tagx</Tag>"));
}

TEST(DomainConfig, OpenedDomainUsesTheLoopbackXmlAndIgnoresCycloneddsUri) {
  // Were the environment consulted, this would make domain creation fail.
  ::setenv("CYCLONEDDS_URI", "file:///nonexistent/derail-must-not-be-read.xml", 1);
  const std::uint32_t id = test::test_domain_id();
  const std::string xml = loopback_domain_config_xml(id, test::test_discovery_tag("config"));
  Domain domain;
  ASSERT_EQ(domain.open(id, xml), DdsStatus::ok);
  EXPECT_EQ(domain.config_xml(), xml);
  EXPECT_TRUE(contains(domain.config_xml(), "name=\"lo\""));
  EXPECT_TRUE(contains(domain.config_xml(), "<AllowMulticast>false</AllowMulticast>"));
  Participant participant;
  EXPECT_EQ(participant.open(domain), DdsStatus::ok);
  ::unsetenv("CYCLONEDDS_URI");
}

TEST(DomainConfig, SecondDomainWithTheSameIdIsRefused) {
  const std::uint32_t id = test::test_domain_id();
  const std::string xml = loopback_domain_config_xml(id, test::test_discovery_tag("twice"));
  Domain first;
  ASSERT_EQ(first.open(id, xml), DdsStatus::ok);
  Domain second;
  EXPECT_EQ(second.open(id, xml), DdsStatus::domain_already_exists);
  EXPECT_FALSE(second.is_open());
}

TEST(DomainConfig, EmptyConfigIsRefusedRatherThanDefaulted) {
  Domain domain;
  EXPECT_EQ(domain.open(test::test_domain_id(), "  \n"), DdsStatus::config_file_empty);
  EXPECT_FALSE(domain.is_open());
}

TEST(DomainConfig, ParticipantNeedsAnOpenDomain) {
  Domain domain;
  Participant participant;
  EXPECT_EQ(participant.open(domain), DdsStatus::not_open);
}

TEST(DomainConfigFile, MissingFileIsReportedWithPathAndReason) {
  const std::string path = "/nonexistent/dir/derail-dds.xml";
  const DomainConfigFile file = read_domain_config_file(path);
  EXPECT_EQ(file.status, DdsStatus::config_file_unreadable);
  EXPECT_TRUE(contains(file.error, path)) << file.error;
  EXPECT_TRUE(contains(file.error, "No such file or directory")) << file.error;

  Domain domain;
  std::string error;
  EXPECT_EQ(domain.open_from_file(test::test_domain_id(), path, error), DdsStatus::config_file_unreadable);
  EXPECT_TRUE(contains(error, path)) << error;
  EXPECT_FALSE(domain.is_open());
}

TEST(DomainConfigFile, DirectoryIsUnreadable) {
  const DomainConfigFile file = read_domain_config_file(std::filesystem::temp_directory_path().string());
  EXPECT_NE(file.status, DdsStatus::ok);
  EXPECT_FALSE(file.error.empty());
}

TEST(DomainConfigFile, EmptyFileIsRefused) {
  const auto path = temp_file("empty.xml", "\n");
  const DomainConfigFile file = read_domain_config_file(path.string());
  EXPECT_EQ(file.status, DdsStatus::config_file_empty);
  EXPECT_TRUE(contains(file.error, path.string())) << file.error;
  std::filesystem::remove(path);
}

TEST(DomainConfigFile, InvalidXmlFailsDomainCreationWithAClearStatus) {
  const auto path = temp_file("bad.xml", "<CycloneDDS><Domain Id=\"any\"><NoSuchElement/>");
  Domain domain;
  std::string error;
  EXPECT_EQ(domain.open_from_file(test::test_domain_id(), path.string(), error), DdsStatus::domain_create_failed);
  EXPECT_TRUE(contains(error, path.string())) << error;
  EXPECT_TRUE(contains(error, "domain_create_failed")) << error;
  std::filesystem::remove(path);
}

TEST(DomainConfigFile, ValidFileOpensTheDomainWithItsContents) {
  const std::uint32_t id = test::test_domain_id();
  const std::string xml = loopback_domain_config_xml(id, test::test_discovery_tag("file"));
  const auto path = temp_file("good.xml", xml);
  Domain domain;
  std::string error;
  ASSERT_EQ(domain.open_from_file(id, path.string(), error), DdsStatus::ok) << error;
  EXPECT_EQ(domain.config_xml(), xml);
  Participant participant;
  EXPECT_EQ(participant.open(domain), DdsStatus::ok);
  std::filesystem::remove(path);
}

// A domain opened from a deployment file carries the monitor's input, derail_track_input.
TEST(DomainConfigFile, DomainFromAFileCarriesTrackInput) {
  const std::uint32_t id = test::test_domain_id();
  const std::string xml = loopback_domain_config_xml(id, test::test_discovery_tag("file-input"));
  const auto path = temp_file("input.xml", xml);
  Domain domain;
  std::string error;
  ASSERT_EQ(domain.open_from_file(id, path.string(), error), DdsStatus::ok) << error;
  std::filesystem::remove(path);
  Participant publisher;
  Participant subscriber;
  ASSERT_EQ(publisher.open(domain), DdsStatus::ok);
  ASSERT_EQ(subscriber.open(domain), DdsStatus::ok);
  Writer<TrackInput> writer;
  Reader<TrackInput> reader;
  ASSERT_EQ(reader.open(subscriber), DdsStatus::ok);
  ASSERT_EQ(writer.open(publisher), DdsStatus::ok);
  ASSERT_TRUE(
      test::wait_until([&] { return writer.counters().readers_matched == 1; }, std::chrono::milliseconds(5000)));
  ASSERT_EQ(writer.write(test::track_input(5, 42.5)), DdsStatus::ok);
  std::array<TrackInput, 2> got{};
  ASSERT_TRUE(test::wait_until([&] { return reader.take(got).count == 1; }, std::chrono::milliseconds(3000)));
  EXPECT_EQ(got[0].sequence_number, 5U);
  EXPECT_EQ(got[0].speed_kmh, 42.5);
  EXPECT_EQ(reader.input_state(), InputState::ok);
}

}  // namespace
}  // namespace derail::dds
