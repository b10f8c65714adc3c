// Test helper: one DDS participant in its own process, with its own identity (or none), for the
// DDS Security tests and the secured-latency benchmark. Each process has its own domain
// configuration, as each deployed program would.
//
//   dds_security_peer ROLE --domain ID --tag TAG (--plain | --pki DIR --identity NAME)
//                     [--identity-ca F] [--cert F] [--key F] [--permissions-ca F]
//                     [--governance F] [--permissions F]     (override one file of the identity)
//                     [--seconds S] [--period-ms P] [--speed KMH] [--start N] [--naming native|ros2]
// Roles:
//   publish-input  writes derail_track_input every P ms for S s: sequence from N (default 0),
//                  speed KMH (default 100), the rest as test::track_input
//   read-outputs   reads derail_status for S s; also tries to open a writer and a reader of
//                  derail_track_input (a read-only client must be refused both)
//   echo           takes derail_track_input and answers each sample at once with a
//                  derail_status whose sequence_number is the input's (round trips), for S s
// At the end (or at the first refusal) one line on stdout, which the tests parse:
//   result domain=ok|refused writer=ok|refused|- reader=ok|refused|- matched=N written=N
//          received=N first_speed=V first_dq=V input_writer=ok|refused|- input_reader=ok|refused|-
// Exit status 0 whatever the verdict (the verdict is the line); 2 for bad arguments. Never runs
// longer than S + 5 s.
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/domain_config.hpp"
#include "derail/dds/domain_security.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/writer.hpp"

namespace {

using namespace derail::dds;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string role;
  std::uint32_t domain = 0;
  std::string tag;
  bool plain = false;
  std::string pki;
  std::string identity;
  SecurityFiles overrides;
  double seconds = 5.0;
  int period_ms = 10;
  double speed = 100.0;
  std::uint32_t start = 0;
  Naming naming = Naming::native;  // the topics' names: derail_track_input or rt/derail/track_input, ...
};

struct Result {
  const char* domain = "-";
  const char* writer = "-";
  const char* reader = "-";
  std::uint32_t matched = 0;
  std::uint32_t written = 0;
  std::uint32_t received = 0;
  double first_speed = -1.0;
  double first_dq = -1.0;
  const char* input_writer = "-";
  const char* input_reader = "-";
};

void report(const Result& r) {
  std::printf(
      "result domain=%s writer=%s reader=%s matched=%u written=%u received=%u first_speed=%.9g "
      "first_dq=%.9g input_writer=%s input_reader=%s\n",
      r.domain, r.writer, r.reader, r.matched, r.written, r.received, r.first_speed, r.first_dq, r.input_writer,
      r.input_reader);
  std::fflush(stdout);
}

int usage(const char* why) {
  std::fprintf(stderr, "dds_security_peer: %s\n", why);
  return 2;
}

void override_file(std::string& target, const std::string& value) {
  if (!value.empty()) target = value;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (argc < 2) return usage("no role");
  o.role = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plain") {
      o.plain = true;
      continue;
    }
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    const std::string v = argv[++i];
    if (a == "--domain")
      o.domain = static_cast<std::uint32_t>(std::strtoul(v.c_str(), nullptr, 10));
    else if (a == "--tag")
      o.tag = v;
    else if (a == "--pki")
      o.pki = v;
    else if (a == "--identity")
      o.identity = v;
    else if (a == "--identity-ca")
      o.overrides.identity_ca = v;
    else if (a == "--cert")
      o.overrides.identity_certificate = v;
    else if (a == "--key")
      o.overrides.private_key = v;
    else if (a == "--permissions-ca")
      o.overrides.permissions_ca = v;
    else if (a == "--governance")
      o.overrides.governance = v;
    else if (a == "--permissions")
      o.overrides.permissions = v;
    else if (a == "--seconds")
      o.seconds = std::strtod(v.c_str(), nullptr);
    else if (a == "--period-ms")
      o.period_ms = static_cast<int>(std::strtol(v.c_str(), nullptr, 10));
    else if (a == "--speed")
      o.speed = std::strtod(v.c_str(), nullptr);
    else if (a == "--start")
      o.start = static_cast<std::uint32_t>(std::strtoul(v.c_str(), nullptr, 10));
    else if (a == "--naming" && parse_naming(v))
      o.naming = *parse_naming(v);
    else
      return usage(("unknown option " + a).c_str());
  }
  if (o.role != "publish-input" && o.role != "read-outputs" && o.role != "echo") return usage("unknown role");
  if (!o.plain && (o.pki.empty() || o.identity.empty())) return usage("give --plain or --pki DIR --identity NAME");

  std::string xml;
  if (o.plain) {
    xml = loopback_domain_config_xml(o.domain, o.tag);
  } else {
    SecurityFiles files = security_files(o.pki, o.identity);
    override_file(files.identity_ca, o.overrides.identity_ca);
    override_file(files.identity_certificate, o.overrides.identity_certificate);
    override_file(files.private_key, o.overrides.private_key);
    override_file(files.permissions_ca, o.overrides.permissions_ca);
    override_file(files.governance, o.overrides.governance);
    override_file(files.permissions, o.overrides.permissions);
    const SecuredConfig config = secured_loopback_domain_config_xml(o.domain, files, o.tag);
    if (config.status != DdsStatus::ok) {
      std::fprintf(stderr, "dds_security_peer: %s\n", config.error.c_str());
      Result r;
      r.domain = "refused";
      report(r);
      return 0;
    }
    xml = config.xml;
  }

  Result r;
  Domain domain;
  Participant participant;
  if (domain.open(o.domain, xml) != DdsStatus::ok || participant.open(domain, o.naming) != DdsStatus::ok) {
    std::fprintf(stderr, "dds_security_peer: domain refused: %s\n", domain.error().c_str());
    r.domain = "refused";
    report(r);
    return 0;
  }
  r.domain = "ok";
  const auto end = Clock::now() + std::chrono::milliseconds(static_cast<long>(o.seconds * 1000.0));

  if (o.role == "publish-input") {
    Writer<TrackInput> writer;
    if (writer.open(participant) != DdsStatus::ok) {
      r.writer = "refused";
      report(r);
      return 0;
    }
    r.writer = "ok";
    auto next = Clock::now();
    for (std::uint32_t n = o.start; Clock::now() < end; ++n) {
      if (writer.write(derail::dds::test::track_input(n, o.speed)) == DdsStatus::ok) ++r.written;
      r.matched = std::max(r.matched, writer.counters().readers_matched);
      next += std::chrono::milliseconds(o.period_ms);
      std::this_thread::sleep_until(next);
    }
  } else if (o.role == "read-outputs") {
    {
      Writer<TrackInput> input_writer;
      r.input_writer = input_writer.open(participant) == DdsStatus::ok ? "ok" : "refused";
      Reader<TrackInput> input_reader;
      r.input_reader = input_reader.open(participant) == DdsStatus::ok ? "ok" : "refused";
    }
    Reader<DerailmentStatus> reader;
    if (reader.open(participant) != DdsStatus::ok) {
      r.reader = "refused";
      report(r);
      return 0;
    }
    r.reader = "ok";
    std::array<DerailmentStatus, 16> got{};
    while (Clock::now() < end) {
      const TakeResult t = reader.take(got);
      for (std::size_t i = 0; i < t.count; ++i) {
        if (r.received++ == 0) r.first_dq = got[i].dq_max;
      }
      r.matched = std::max(r.matched, reader.counters().writers_matched);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  } else {  // echo: the monitor's side of a round trip, answering at once
    Reader<TrackInput> reader;
    Writer<DerailmentStatus> writer;
    if (reader.open(participant) != DdsStatus::ok) {
      r.reader = "refused";
      report(r);
      return 0;
    }
    if (writer.open(participant) != DdsStatus::ok) {
      r.writer = "refused";
      report(r);
      return 0;
    }
    r.reader = "ok";
    r.writer = "ok";
    std::array<TrackInput, 16> got{};
    while (Clock::now() < end) {
      const TakeResult t = reader.take(got);
      for (std::size_t i = 0; i < t.count; ++i) {
        if (r.received++ == 0) r.first_speed = got[i].speed_kmh;
        DerailmentStatus answer{};
        answer.sequence_number = got[i].sequence_number;
        answer.time_ns = got[i].time_ns;
        answer.dq_max = got[i].speed_kmh / 1000.0;
        if (writer.write(answer) == DdsStatus::ok) ++r.written;
      }
      if (t.count == 0) std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    r.matched = writer.counters().readers_matched;
  }
  report(r);
  return 0;
}
