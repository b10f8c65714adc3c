// What DDS Security costs in latency over loopback: round trips between two participants in two
// processes, plain and secured, in one run (not Google Benchmark: it paces samples in real time).
//
//   dds_security_latency [--samples 3000] [--period-us 1000] [--pki DIR] [--csv FILE]
//
// This process (the test bench identity, "tester") writes one derail_track_input sample, stamped,
// and waits for the derail_status a dds_security_peer echo (the monitor identity) answers with
// the same sequence number, then waits for the next period. Both modes run at once, each with
// its own domain and echo, alternating sample by sample (a load on the machine meanwhile falls
// on both alike). Round trip = answer taken - input
// written (CLOCK_MONOTONIC); one way is about half of it. Both sides poll their readers every
// 20 us (the same in both modes), which adds up to about 2 x 20 us plus the wake-up latency to
// every round trip. Secured = the test PKI's governance: RTPS messages, metadata and data
// encrypted (AES-GCM), so each sample is encrypted and authenticated twice (submessage and
// message) and decrypted twice on each side. The first 100 round trips of each mode are warm-up,
// not counted. Not a real-time machine: the figures are indicative, the ratio less so.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "dds/dds_security_support.hpp"
#include "derail/clocks/clocks.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/domain_config.hpp"
#include "derail/dds/domain_security.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"
#include "derail/dds/writer.hpp"

using namespace derail;
using namespace derail::dds;

namespace {

using std::chrono::milliseconds;
constexpr std::size_t kWarmUp = 100;

struct Stats {
  std::string mode;
  std::size_t samples = 0;
  std::size_t lost = 0;
  std::vector<double> rtt_us;
  double percentile(double p) const {
    if (rtt_us.empty()) return 0.0;
    std::vector<double> v = rtt_us;
    std::sort(v.begin(), v.end());
    const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
    return v[i];
  }
};

// One mode's side of the bench: its own domain (id and tag), writer, reader and echo process.
struct Mode {
  Stats stats;
  Domain domain;
  Participant participant;
  Writer<TrackInput> writer;
  Reader<DerailmentStatus> reader;
  test::ChildProcess echo;
  std::string log;
};

bool open_mode(Mode& m, bool secured, std::uint32_t domain_id, const std::string& pki, double seconds,
               std::string& error) {
  m.stats.mode = secured ? "secured" : "plain";
  const std::string tag = "derail-bench-" + std::to_string(getpid()) + "-" + m.stats.mode;
  std::string xml = loopback_domain_config_xml(domain_id, tag);
  if (secured) {
    const SecuredConfig c = secured_loopback_domain_config_xml(domain_id, security_files(pki, "tester"), tag);
    if (c.status != DdsStatus::ok) {
      error = c.error;
      return false;
    }
    xml = c.xml;
  }
  if (m.domain.open(domain_id, xml) != DdsStatus::ok) {
    error = m.domain.error();
    return false;
  }
  if (m.domain.security_enabled() != secured) {
    error = "the domain's security is not what was asked";
    return false;
  }
  if (m.participant.open(m.domain) != DdsStatus::ok || m.writer.open(m.participant) != DdsStatus::ok ||
      m.reader.open(m.participant) != DdsStatus::ok) {
    error = "cannot open the bench's writer and reader";
    return false;
  }
  std::vector<std::string> args = {
      DERAIL_DDS_SECURITY_PEER,      "echo", "--domain", std::to_string(domain_id), "--tag", tag, "--seconds",
      fmt::format("{:.0f}", seconds)};
  if (secured) {
    args.insert(args.end(), {"--pki", pki, "--identity", "monitor"});
  } else {
    args.emplace_back("--plain");
  }
  m.log = (std::filesystem::temp_directory_path() / (tag + ".log")).string();
  if (!m.echo.start(args, m.log)) {
    error = "cannot start " + std::string(DERAIL_DDS_SECURITY_PEER);
    return false;
  }
  return true;
}

bool matched(Mode& m) { return m.writer.counters().readers_matched == 1 && m.reader.counters().writers_matched == 1; }

// One round trip of sample n; recorded unless warm-up.
void round_trip(Mode& m, std::uint32_t n, bool record) {
  std::array<DerailmentStatus, 16> got{};
  TrackInput in = test::track_input(n, 100.0);
  const std::int64_t sent = clocks::monotonic_ns();
  in.time_ns = sent;
  bool answered = false;
  if (m.writer.write(in) == DdsStatus::ok) {
    const std::int64_t give_up = sent + 1'000'000'000;
    while (!answered && clocks::monotonic_ns() < give_up) {
      const TakeResult t = m.reader.take(got);
      for (std::size_t i = 0; i < t.count; ++i) {
        if (got[i].sequence_number != n) continue;  // a late answer to an earlier sample
        answered = true;
        if (record) m.stats.rtt_us.push_back(static_cast<double>(clocks::monotonic_ns() - sent) * 1e-3);
      }
      if (!answered) std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
  }
  if (record) {
    ++m.stats.samples;
    if (!answered) ++m.stats.lost;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"round-trip latency over loopback DDS, plain and secured (DDS Security), in one run"};
  std::size_t samples = 3000;
  long period_us = 1000;
  std::string pki = DERAIL_DDS_SECURITY_PKI;
  std::string csv;
  app.add_option("--samples", samples, "round trips per mode (after 100 of warm-up)")->capture_default_str();
  app.add_option("--period-us", period_us, "from one input sample to the next")->capture_default_str();
  app.add_option("--pki", pki, "test PKI (scripts/make-dds-security.sh DIR --domain 0-199)")->capture_default_str();
  app.add_option("--csv", csv, "write every round trip: mode,rtt_us");
  CLI11_PARSE(app, argc, argv);
  if (!std::filesystem::exists(pki + "/tester_cert.pem")) {
    std::fprintf(stderr,
                 "dds_security_latency: no test PKI in %s: run scripts/make-dds-security.sh %s --domain 0-199 "
                 "(or ctest -R dds_security_pki)\n",
                 pki.c_str(), pki.c_str());
    return 2;
  }
  const std::uint32_t plain_id = 100U + static_cast<std::uint32_t>(getpid()) % 100U;
  const std::uint32_t secured_id = 100U + (plain_id - 100U + 50U) % 100U;
  // Both modes at once, alternating sample by sample: whatever else loads the machine meanwhile
  // loads both alike.
  const double seconds = 20.0 + static_cast<double>(samples + kWarmUp) * static_cast<double>(period_us) * 4e-6;
  std::array<Mode, 2> modes;
  for (int m = 0; m < 2; ++m) {
    std::string error;
    if (!open_mode(modes[static_cast<std::size_t>(m)], m == 1, m == 1 ? secured_id : plain_id, pki, seconds, error)) {
      std::fprintf(stderr, "dds_security_latency: %s: %s\n", m == 1 ? "secured" : "plain", error.c_str());
      return 1;
    }
  }
  if (!test::wait_until([&] { return matched(modes[0]) && matched(modes[1]); }, milliseconds(20000))) {
    std::fprintf(stderr, "dds_security_latency: the echoes did not match within 20 s:\n%s\n%s\n",
                 modes[0].echo.log().c_str(), modes[1].echo.log().c_str());
    return 1;
  }
  std::this_thread::sleep_for(milliseconds(500));  // matched both ways
  auto next = std::chrono::steady_clock::now();
  for (std::uint32_t n = 0; n < samples + kWarmUp; ++n) {
    for (Mode& m : modes) {
      round_trip(m, n, n >= kWarmUp);
      next += std::chrono::microseconds(period_us);
      std::this_thread::sleep_until(next);
    }
  }
  for (Mode& m : modes) {
    m.echo.signal(SIGTERM);
    m.echo.wait(milliseconds(5000));
    std::filesystem::remove(m.log);
  }
  std::array<Stats, 2> stats{modes[0].stats, modes[1].stats};
  fmt::print("DDS round trip over loopback (derail_track_input -> derail_status), {} samples each, one every {} us\n",
             samples, period_us);
  fmt::print("{:<8} {:>8} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "mode", "samples", "lost", "p50 us", "p90 us",
             "p99 us", "p99.9 us", "max us");
  for (const Stats& s : stats) {
    fmt::print("{:<8} {:>8} {:>6} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f}\n", s.mode, s.samples, s.lost,
               s.percentile(0.5), s.percentile(0.9), s.percentile(0.99), s.percentile(0.999), s.percentile(1.0));
  }
  const Stats& p = stats[0];
  const Stats& q = stats[1];
  if (p.percentile(0.5) > 0 && p.percentile(0.99) > 0) {
    fmt::print("secured - plain: p50 +{:.1f} us ({:.2f}x), p99 +{:.1f} us ({:.2f}x); one way is about half\n",
               q.percentile(0.5) - p.percentile(0.5), q.percentile(0.5) / p.percentile(0.5),
               q.percentile(0.99) - p.percentile(0.99), q.percentile(0.99) / p.percentile(0.99));
  }
  if (!csv.empty()) {
    std::string text = "mode,rtt_us\n";
    for (const Stats& s : stats)
      for (const double v : s.rtt_us) text += fmt::format("{},{:.3f}\n", s.mode, v);
    const std::string tmp = csv + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    const bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (f != nullptr && std::fclose(f) != 0) return 1;
    if (!ok || std::rename(tmp.c_str(), csv.c_str()) != 0) {
      std::remove(tmp.c_str());
      std::fprintf(stderr, "dds_security_latency: %s: write failed\n", csv.c_str());
      return 1;
    }
  }
  return (p.lost + q.lost) == 0 ? 0 : 1;
}
