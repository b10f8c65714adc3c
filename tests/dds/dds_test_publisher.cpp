// Test helper: publishes TrackInput on derail_track_input on the loopback domain from its own
// process.
//   dds_test_publisher DOMAIN_ID TAG PERIOD_MS COUNT
// Writes COUNT samples (sequence 0..COUNT-1, speed 0.5 km/h per sample, the rest as
// test::track_input) every PERIOD_MS, then
// exits cleanly; COUNT 0 = until killed, but never longer than 20 s (no stray processes).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/domain_config.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/writer.hpp"

int main(int argc, char** argv) {
  using namespace derail::dds;
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s DOMAIN_ID TAG PERIOD_MS COUNT\n", argv[0]);
    return 2;
  }
  const auto domain_id = static_cast<std::uint32_t>(std::strtoul(argv[1], nullptr, 10));
  const std::string tag = argv[2];
  const auto period = std::chrono::milliseconds(std::strtol(argv[3], nullptr, 10));
  const auto count = static_cast<std::uint32_t>(std::strtoul(argv[4], nullptr, 10));

  Domain domain;
  Participant participant;
  Writer<TrackInput> writer;
  if (domain.open(domain_id, loopback_domain_config_xml(domain_id, tag)) != DdsStatus::ok ||
      participant.open(domain) != DdsStatus::ok || writer.open(participant) != DdsStatus::ok) {
    std::fprintf(stderr, "dds_test_publisher: cannot open the DDS writer\n");
    return 1;
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  auto next = std::chrono::steady_clock::now();
  for (std::uint32_t i = 0; (count == 0 || i < count) && std::chrono::steady_clock::now() < give_up; ++i) {
    writer.write(test::track_input(i, 0.5 * i));
    next += period;
    std::this_thread::sleep_until(next);
  }
  return 0;
}
