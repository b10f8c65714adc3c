// DDS Security on the loopback domain (Cyclone 0.10 builtin plugins, the test PKI of
// scripts/make-dds-security.sh): the secured configuration, Domain::security_enabled() read back
// from Cyclone, and who gets through. This process plays the monitor (its identity: subscribe
// derail_track_input, publish the outputs); every other participant is a dds_security_peer in
// its own process with its own identity:
//   publisher  (authorised)                         its samples reach the monitor
//   untrusted  (the publisher's name, another CA)   never, and the monitor sees no writer
//   nowrite    (authenticated, may not publish)     never: Cyclone refuses its writer
//   forged     (nowrite with permissions signed by another CA)   never: the monitor refuses it
//   expired    (certificate expired yesterday)      never: refused locally, and (run 3 days in
//                                                    the past under faketime) by the monitor
//   plain      (no security at all)                 never
// Each refusal is checked with the authorised publisher running beside it (the monitor was
// reachable all along, and only the authorised samples arrived), and the input is reported
// lost (no writer), never as other values, while only the refused one publishes.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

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

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string test_name() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

std::string log_path(const std::string& what) {
  return (fs::path(::testing::TempDir()) /
          ("derail_security_" + std::to_string(getpid()) + "_" + test_name() + "_" + what + ".log"))
      .string();
}

// ---------------------------------------------------------------------------------------------
// The configuration

TEST(SecuredConfig, LoopbackXmlWithTheSecuritySection) {
  const SecurityFiles files = security_files(test::pki_dir(), "monitor");
  const SecuredConfig config = secured_loopback_domain_config_xml(0, files, "tag-1");
  ASSERT_EQ(config.status, DdsStatus::ok) << config.error;
  const std::string& xml = config.xml;
  // Everything of the plain loopback configuration, unchanged ...
  const std::string plain = loopback_domain_config_xml(0, "tag-1");
  for (const char* part :
       {"<Domain Id=\"0\">", "<NetworkInterface name=\"lo\"/>", "<AllowMulticast>false</AllowMulticast>",
        "<Peer Address=\"127.0.0.1\"/>", "<Tag>tag-1</Tag>", "<SharedMemory><Enable>false</Enable></SharedMemory>"}) {
    EXPECT_TRUE(contains(plain, part)) << part;
    EXPECT_TRUE(contains(xml, part)) << part;
  }
  // ... plus the three plugins and the six files, by absolute file: URIs.
  EXPECT_TRUE(contains(xml, "<Security><Authentication><Library path=\"dds_security_auth\""));
  EXPECT_TRUE(contains(xml, "<IdentityCA>file:" + test::pki_file("identity_ca.pem") + "</IdentityCA>"));
  EXPECT_TRUE(
      contains(xml, "<IdentityCertificate>file:" + test::pki_file("monitor_cert.pem") + "</IdentityCertificate>"));
  EXPECT_TRUE(contains(xml, "<PrivateKey>file:" + test::pki_file("monitor_key.pem") + "</PrivateKey>"));
  EXPECT_TRUE(contains(xml, "<AccessControl><Library path=\"dds_security_ac\""));
  EXPECT_TRUE(contains(xml, "<PermissionsCA>file:" + test::pki_file("permissions_ca.pem") + "</PermissionsCA>"));
  EXPECT_TRUE(contains(xml, "<Governance>file:" + test::pki_file("governance.p7s") + "</Governance>"));
  EXPECT_TRUE(contains(xml, "<Permissions>file:" + test::pki_file("monitor_permissions.p7s") + "</Permissions>"));
  EXPECT_TRUE(contains(xml, "<Cryptographic><Library path=\"dds_security_crypto\""));
  EXPECT_FALSE(contains(xml, "${"));
  EXPECT_FALSE(contains(plain, "<Security>"));
}

TEST(SecuredConfig, SecurityFilesAreNamedAsTheScriptWritesThem) {
  const SecurityFiles f = security_files("/etc/derail/dds/", "publisher");
  EXPECT_EQ(f.identity_ca, "/etc/derail/dds/identity_ca.pem");
  EXPECT_EQ(f.identity_certificate, "/etc/derail/dds/publisher_cert.pem");
  EXPECT_EQ(f.private_key, "/etc/derail/dds/publisher_key.pem");
  EXPECT_EQ(f.permissions_ca, "/etc/derail/dds/permissions_ca.pem");
  EXPECT_EQ(f.governance, "/etc/derail/dds/governance.p7s");
  EXPECT_EQ(f.permissions, "/etc/derail/dds/publisher_permissions.p7s");
  EXPECT_EQ(security_files("relative/dir", "x").identity_ca.front(), '/');  // made absolute
}

TEST(SecuredConfig, RefusalsNameTheFileAndTheRule) {
  const SecurityFiles good = security_files(test::pki_dir(), "monitor");
  {
    SecurityFiles f = good;
    f.permissions = test::pki_file("absent_permissions.p7s");
    const SecuredConfig c = secured_loopback_domain_config_xml(0, f);
    EXPECT_EQ(c.status, DdsStatus::security_file_refused);
    EXPECT_TRUE(contains(c.error, "DDS Security permissions: " + f.permissions + ": cannot examine: No such file"))
        << c.error;
    EXPECT_TRUE(c.xml.empty());
  }
  {
    SecurityFiles f = good;
    f.governance = "governance.p7s";
    const SecuredConfig c = secured_loopback_domain_config_xml(0, f);
    EXPECT_TRUE(contains(c.error, "DDS Security governance 'governance.p7s': not an absolute path")) << c.error;
  }
  for (const char* bad : {"/etc/a<b.pem", "/etc/a&b.pem", "/etc/${HOME}.pem", "/etc/a\"b.pem"}) {
    SecurityFiles f = good;
    f.identity_ca = bad;
    const SecuredConfig c = secured_loopback_domain_config_xml(0, f);
    EXPECT_EQ(c.status, DdsStatus::security_file_refused) << bad;
    EXPECT_TRUE(contains(c.error, std::string("DDS Security identity CA '") + bad + "': contains")) << c.error;
  }
  // A private key others can read, a certificate others can write: copies with those modes.
  const fs::path dir = fs::path(::testing::TempDir()) / ("derail_security_modes_" + std::to_string(getpid()));
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0700);
  const fs::path key = dir / "monitor_key.pem";
  const fs::path cert = dir / "monitor_cert.pem";
  fs::copy_file(good.private_key, key, fs::copy_options::overwrite_existing);
  fs::copy_file(good.identity_certificate, cert, fs::copy_options::overwrite_existing);
  ::chmod(key.c_str(), 0644);
  {
    SecurityFiles f = good;
    f.private_key = key.string();
    const SecuredConfig c = secured_loopback_domain_config_xml(0, f);
    EXPECT_TRUE(
        contains(c.error, "DDS Security private key: " + key.string() + ": private key readable by group or others"))
        << c.error;
  }
  ::chmod(cert.c_str(), 0666);
  {
    SecurityFiles f = good;
    f.identity_certificate = cert.string();
    const SecuredConfig c = secured_loopback_domain_config_xml(0, f);
    EXPECT_TRUE(
        contains(c.error, "DDS Security identity certificate: " + cert.string() + ": writable by group or others"))
        << c.error;
  }
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// The domain: security as Cyclone applied it

TEST(SecuredDomain, SecurityEnabledIsReadBackFromCyclone) {
  const std::uint32_t id = test::test_domain_id();
  {
    Domain plain;
    ASSERT_EQ(plain.open(id, loopback_domain_config_xml(id, test::test_discovery_tag(test_name()))), DdsStatus::ok);
    EXPECT_FALSE(plain.security_enabled());
  }
  const SecuredConfig config = secured_loopback_domain_config_xml(id, security_files(test::pki_dir(), "monitor"),
                                                                  test::test_discovery_tag(test_name()));
  ASSERT_EQ(config.status, DdsStatus::ok) << config.error;
  Domain secured;
  ASSERT_EQ(secured.open(id, config.xml), DdsStatus::ok) << secured.error();
  EXPECT_TRUE(secured.security_enabled());
  Participant participant;
  EXPECT_EQ(participant.open(secured), DdsStatus::ok);
  secured.close();
  EXPECT_FALSE(secured.security_enabled());
}

// A <Security> section under a <Domain Id> that does not apply is ignored by Cyclone: the text
// has it, the domain does not run it, and security_enabled() says so.
TEST(SecuredDomain, SecuritySectionOfAnotherDomainIdIsNotSecurity) {
  const std::uint32_t id = test::test_domain_id();
  const std::uint32_t other = id == 199 ? 198 : id + 1;
  const SecuredConfig other_config =
      secured_loopback_domain_config_xml(other, security_files(test::pki_dir(), "monitor"), "x");
  ASSERT_EQ(other_config.status, DdsStatus::ok) << other_config.error;
  // The other id's secured block first, then this id's plain one.
  std::string xml = other_config.xml;
  const std::string plain = loopback_domain_config_xml(id, test::test_discovery_tag(test_name()));
  const std::string plain_domain =
      plain.substr(plain.find("<Domain"), plain.rfind("</CycloneDDS>") - plain.find("<Domain"));
  xml.insert(xml.rfind("</CycloneDDS>"), plain_domain);
  ASSERT_TRUE(contains(xml, "<Security>"));
  Domain domain;
  ASSERT_EQ(domain.open(id, xml), DdsStatus::ok) << domain.error();
  EXPECT_FALSE(domain.security_enabled());
}

TEST(SecuredDomain, ExpiredIdentityIsRefusedAtOpenWithCyclonesReason) {
  const std::uint32_t id = test::test_domain_id();
  const SecuredConfig config = secured_loopback_domain_config_xml(id, security_files(test::pki_dir(), "expired"),
                                                                  test::test_discovery_tag(test_name()));
  ASSERT_EQ(config.status, DdsStatus::ok) << config.error;
  Domain domain;
  EXPECT_EQ(domain.open(id, config.xml), DdsStatus::domain_create_failed);
  EXPECT_FALSE(domain.is_open());
  EXPECT_FALSE(domain.security_enabled());
  EXPECT_TRUE(contains(domain.error(), "first participant was refused")) << domain.error();
  EXPECT_TRUE(contains(domain.error(), "certificate has expired")) << domain.error();
}

TEST(SecuredDomain, IdentityOfAnotherCaIsRefusedAtOpen) {
  const std::uint32_t id = test::test_domain_id();
  SecurityFiles files = security_files(test::pki_dir(), "untrusted");  // trusts identity_ca.pem
  files.permissions = test::pki_file("publisher_permissions.p7s");     // the name it borrows
  const SecuredConfig config = secured_loopback_domain_config_xml(id, files, test::test_discovery_tag(test_name()));
  ASSERT_EQ(config.status, DdsStatus::ok) << config.error;
  Domain domain;
  EXPECT_EQ(domain.open(id, config.xml), DdsStatus::domain_create_failed);
  EXPECT_TRUE(contains(domain.error(), "unable to get local issuer certificate")) << domain.error();
}

TEST(SecuredDomain, OpenFromFileRunsSecured) {
  const std::uint32_t id = test::test_domain_id();
  const SecuredConfig config = secured_loopback_domain_config_xml(id, security_files(test::pki_dir(), "monitor"),
                                                                  test::test_discovery_tag(test_name()));
  ASSERT_EQ(config.status, DdsStatus::ok) << config.error;
  const fs::path path = fs::path(::testing::TempDir()) / ("derail_security_" + std::to_string(getpid()) + ".xml");
  std::ofstream(path) << config.xml;
  ::chmod(path.c_str(), 0644);
  Domain domain;
  std::string error;
  ASSERT_EQ(domain.open_from_file(id, path.string(), error), DdsStatus::ok) << error;
  EXPECT_TRUE(domain.security_enabled());
  domain.close();
  // A configuration file others may change is refused before Cyclone sees it.
  ::chmod(path.c_str(), 0666);
  EXPECT_EQ(domain.open_from_file(id, path.string(), error), DdsStatus::config_file_unreadable);
  EXPECT_TRUE(contains(error, path.string() + ": writable by group or others")) << error;
  fs::remove(path);
}

// ---------------------------------------------------------------------------------------------
// Who gets through

constexpr double kAuthorisedSpeed = 111.0;  // km/h of the authorised publisher's samples
constexpr double kRefusedSpeed = 222.0;     // km/h of the refused participant's samples

class SecuredPubSub : public ::testing::Test {
 protected:
  void SetUp() override {
    tag_ = test::test_discovery_tag(test_name());
    const SecuredConfig config =
        secured_loopback_domain_config_xml(id_, security_files(test::pki_dir(), "monitor"), tag_);
    ASSERT_EQ(config.status, DdsStatus::ok) << config.error;
    ASSERT_EQ(domain_.open(id_, config.xml), DdsStatus::ok) << domain_.error();
    ASSERT_TRUE(domain_.security_enabled());
    ASSERT_EQ(participant_.open(domain_, naming()), DdsStatus::ok);
    ASSERT_EQ(reader_.open(participant_), DdsStatus::ok);
  }
  // The names the monitor's participant uses (SecuredPubSubRos2: ROS 2's). One participant a process:
  // a second one on a secured domain leaves Cyclone 0.10.2's allocations behind for LeakSanitizer.
  virtual Naming naming() const { return Naming::native; }

  // The client (a read-outputs peer) runs for its 4 s while `publisher` writes the status every
  // 10 ms: it gets the status and is refused the input, writer and reader.
  static void expect_client_reads_the_status_only(const Participant& publisher,
                                                  const std::vector<std::string>& client_args) {
    Writer<DerailmentStatus> status;
    ASSERT_EQ(status.open(publisher), DdsStatus::ok);
    test::ChildProcess client;
    ASSERT_TRUE(client.start(client_args, log_path("client")));
    DerailmentStatus sample{};
    sample.dq_max = 0.5;
    const auto end = std::chrono::steady_clock::now() + milliseconds(4500);
    for (std::uint32_t n = 0; std::chrono::steady_clock::now() < end; ++n) {
      sample.sequence_number = n;
      ASSERT_EQ(status.write(sample), DdsStatus::ok);
      std::this_thread::sleep_for(milliseconds(10));
    }
    client.wait();
    const auto result = test::peer_result(client.log());
    ASSERT_FALSE(result.empty()) << client.log();
    EXPECT_EQ(result.at("domain"), "ok");
    EXPECT_EQ(result.at("reader"), "ok");
    EXPECT_NE(result.at("received"), "0") << client.log();
    EXPECT_EQ(result.at("first_dq"), "0.5");
    EXPECT_EQ(result.at("input_writer"), "refused");
    EXPECT_EQ(result.at("input_reader"), "refused");
  }

  // Takes what arrived; counts samples by their speed (anything else is a wrong value).
  void drain() {
    std::array<TrackInput, 16> got{};
    const TakeResult r = reader_.take(got);
    for (std::size_t i = 0; i < r.count; ++i) {
      if (got[i].speed_kmh == kAuthorisedSpeed) {
        ++authorised_;
        EXPECT_EQ(got[i].curvature_per_m, 1.0 / 600.0);
        EXPECT_EQ(got[i].cant_mm, 150.0);
      } else if (got[i].speed_kmh == kRefusedSpeed) {
        ++refused_;
      } else {
        ++other_;
      }
    }
  }

  // Drains for `duration`; checks at every step that the input is reported lost.
  void expect_input_lost_for(milliseconds duration) {
    const auto end = std::chrono::steady_clock::now() + duration;
    std::size_t polls = 0;
    std::size_t not_lost = 0;
    while (std::chrono::steady_clock::now() < end) {
      drain();
      ++polls;
      if (!is_input_lost(reader_.input_state())) ++not_lost;
      std::this_thread::sleep_for(milliseconds(20));
    }
    EXPECT_EQ(not_lost, 0U) << "input not reported lost in " << not_lost << " of " << polls << " polls";
    EXPECT_EQ(reader_.input_state(), InputState::no_writer);
    EXPECT_EQ(reader_.counters().writers_matched, 0U);
    EXPECT_EQ(reader_.counters().samples_taken, 0U);
    EXPECT_EQ(authorised_ + refused_ + other_, 0U);
  }

  // The refused peer's arguments run for `seconds` while: first it alone (input lost), then the
  // authorised publisher beside it (its samples arrive, the refused one's never).
  void run_refused(const std::vector<std::string>& refused_args, const std::vector<std::string>& env = {}) {
    test::ChildProcess refused;
    ASSERT_TRUE(refused.start(refused_args, log_path("refused"), env));
    // Authentication on loopback takes well under a second (the authorised publisher's first
    // sample arrives in ~0.2-0.6 s here, more under ASan): 3 s alone is ample.
    expect_input_lost_for(milliseconds(3000));

    test::ChildProcess authorised;
    ASSERT_TRUE(authorised.start(test::peer_args("publish-input", id_, tag_, "publisher",
                                                 {"--seconds", "4", "--speed", std::to_string(kAuthorisedSpeed)}),
                                 log_path("authorised")));
    EXPECT_TRUE(test::wait_until(
        [&] {
          drain();
          return authorised_ >= 50;
        },
        milliseconds(10000)))
        << "the authorised publisher never got through: " << authorised.log();
    EXPECT_EQ(reader_.input_state(), InputState::ok);
    EXPECT_EQ(reader_.counters().writers_matched, 1U);  // the authorised writer only
    authorised.wait();
    refused.wait();
    drain();
    EXPECT_EQ(refused_, 0U);
    EXPECT_EQ(other_, 0U);
    EXPECT_EQ(reader_.counters().writers_matched, 0U);
    refused_result_ = test::peer_result(refused.log());
    refused_log_ = refused.log();
    ASSERT_FALSE(refused_result_.empty()) << refused_log_;
  }

  std::vector<std::string> refused_publisher(const std::string& identity, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"--seconds", "7", "--speed", std::to_string(kRefusedSpeed)};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::peer_args("publish-input", id_, tag_, identity, args);
  }

  const std::uint32_t id_ = test::test_domain_id();
  std::string tag_;
  Domain domain_;
  Participant participant_;
  Reader<TrackInput> reader_;
  std::size_t authorised_ = 0;
  std::size_t refused_ = 0;
  std::size_t other_ = 0;
  std::map<std::string, std::string> refused_result_;
  std::string refused_log_;
};

TEST_F(SecuredPubSub, AuthorisedPublisherReachesTheMonitorAndItsEndIsInputLost) {
  EXPECT_EQ(reader_.input_state(), InputState::no_writer);
  test::ChildProcess publisher;
  const auto started = std::chrono::steady_clock::now();
  ASSERT_TRUE(publisher.start(test::peer_args("publish-input", id_, tag_, "publisher",
                                              {"--seconds", "3", "--speed", std::to_string(kAuthorisedSpeed)}),
                              log_path("publisher")));
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return authorised_ >= 1;
      },
      milliseconds(10000)))
      << publisher.log();
  RecordProperty(
      "first_secured_sample_after_ms",
      static_cast<int>(std::chrono::duration_cast<milliseconds>(std::chrono::steady_clock::now() - started).count()));
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return authorised_ >= 50;
      },
      milliseconds(5000)));
  EXPECT_EQ(reader_.input_state(), InputState::ok);
  EXPECT_EQ(other_, 0U);
  // The publisher's end (clean exit after 3 s) is input lost.
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return reader_.counters().writers_lost == 1;
      },
      milliseconds(8000)));
  EXPECT_EQ(reader_.input_state(), InputState::no_writer);
  publisher.wait();
  const auto result = test::peer_result(publisher.log());
  EXPECT_EQ(result.at("domain"), "ok");
  EXPECT_EQ(result.at("writer"), "ok");
  EXPECT_EQ(result.at("matched"), "1");
}

TEST_F(SecuredPubSub, UntrustedIdentityNeverReachesTheMonitor) {
  // The publisher's subject name and genuine signed permissions, a certificate from another CA
  // (which it trusts itself, so it starts): the monitor's authentication refuses it.
  run_refused(refused_publisher("untrusted", {"--identity-ca", test::pki_file("untrusted_ca.pem"), "--permissions",
                                              test::pki_file("publisher_permissions.p7s")}));
  EXPECT_EQ(refused_result_["domain"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["writer"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["matched"], "0") << refused_log_;
  EXPECT_NE(refused_result_["written"], "0") << refused_log_;
}

TEST_F(SecuredPubSub, IdentityWithoutWritePermissionNeverReachesTheMonitor) {
  run_refused(refused_publisher("nowrite"));
  EXPECT_EQ(refused_result_["domain"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["writer"], "refused") << refused_log_;  // by its own access control
}

TEST_F(SecuredPubSub, ForgedPermissionsNeverReachTheMonitor) {
  // nowrite's genuine identity with permissions granting the input, signed by a CA the monitor
  // does not trust (it trusts that CA itself, so its own checks pass and it writes).
  run_refused(refused_publisher(
      "nowrite", {"--permissions-ca", test::pki_file("untrusted_ca.pem"), "--governance",
                  test::pki_file("forged_governance.p7s"), "--permissions", test::pki_file("forged_permissions.p7s")}));
  EXPECT_EQ(refused_result_["domain"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["writer"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["matched"], "0") << refused_log_;
  EXPECT_NE(refused_result_["written"], "0") << refused_log_;
}

TEST_F(SecuredPubSub, ExpiredIdentityNeverReachesTheMonitor) {
  // Cyclone refuses to create a participant with an expired certificate.
  run_refused(refused_publisher("expired"));
  EXPECT_EQ(refused_result_["domain"], "refused") << refused_log_;
  EXPECT_TRUE(contains(refused_log_, "certificate has expired")) << refused_log_;
}

// The same certificate presented by a participant whose clock is 3 days behind (faketime), for
// which it is still valid: its own checks pass, the monitor's check of the remote certificate
// refuses it.
TEST_F(SecuredPubSub, ExpiredIdentityFromAParticipantWithAnOldClockNeverReachesTheMonitor) {
  if (!fs::exists(DERAIL_LIBFAKETIME)) {
    GTEST_FAIL() << DERAIL_LIBFAKETIME << " missing: install the Debian package faketime (scripts/extra-packages.txt)";
  }
  run_refused(refused_publisher("expired"),
              {"LD_PRELOAD=" DERAIL_LIBFAKETIME, "FAKETIME=-3d", "FAKETIME_DONT_FAKE_MONOTONIC=1",
               "FAKETIME_DONT_RESET=1", "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0"});
  EXPECT_EQ(refused_result_["domain"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["writer"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["matched"], "0") << refused_log_;
  EXPECT_NE(refused_result_["written"], "0") << refused_log_;
}

TEST_F(SecuredPubSub, UnsecuredParticipantNeverReachesTheMonitor) {
  run_refused(refused_publisher(""));  // --plain: no security at all
  EXPECT_EQ(refused_result_["domain"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["writer"], "ok") << refused_log_;
  EXPECT_EQ(refused_result_["matched"], "0") << refused_log_;
}

TEST_F(SecuredPubSub, ReadOnlyClientGetsTheOutputsAndNothingElse) {
  // The monitor publishes its status; the read-only client takes it, and may neither publish
  // nor subscribe the input. The monitor itself may not publish the input either.
  Writer<TrackInput> own_input;
  EXPECT_EQ(own_input.open(participant_), DdsStatus::writer_create_failed);
  expect_client_reads_the_status_only(participant_,
                                      test::peer_args("read-outputs", id_, tag_, "readonly", {"--seconds", "4"}));
}

// A ROS 2 node with the SROS2 enclave /derail/observer of the script's keystore (the project's CAs,
// every file taken from the enclave's directory) reads the monitor's status under ROS 2 names, and
// may neither publish nor subscribe the input.
class SecuredPubSubRos2 : public SecuredPubSub {
 protected:
  Naming naming() const override { return Naming::ros2; }
};

TEST_F(SecuredPubSubRos2, TheSros2EnclaveOfTheProjectsCaReadsTheStatusUnderRos2NamesAndNothingElse) {
  const std::string enclave = test::pki_file("ros2_keystore/enclaves/derail/observer/");
  expect_client_reads_the_status_only(
      participant_,
      test::peer_args(
          "read-outputs", id_, tag_, "ros2_observer",
          {"--seconds", "4", "--naming", "ros2", "--identity-ca", enclave + "identity_ca.cert.pem", "--cert",
           enclave + "cert.pem", "--key", enclave + "key.pem", "--permissions-ca", enclave + "permissions_ca.cert.pem",
           "--governance", enclave + "governance.p7s", "--permissions", enclave + "permissions.p7s"}));
}

}  // namespace
}  // namespace derail::dds
