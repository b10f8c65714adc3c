#pragma once
// Helpers shared by the DDS tests: an isolated loopback domain per test process, and bounded
// waiting (no test loops forever).
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include "derail/dds/domain_config.hpp"
#include "derail/dds/topic_types.hpp"

namespace derail::dds::test {

// Spread over ids 100..199 by pid, so tests running at the same time rarely share ports.
inline std::uint32_t test_domain_id() { return 100U + static_cast<std::uint32_t>(getpid()) % 100U; }

// Discovery/Tag unique to this process and test: participants of other tests (or other
// users) on the same domain id never match ours.
inline std::string test_discovery_tag(const std::string& test_name) {
  return "derail-test-" + std::to_string(getpid()) + "-" + test_name;
}

// A plausible derail_track_input sample: sequence `n`, the given speed, a 600 m left-hand curve
// with 150 mm cant and a valid preview of a straight 800 m ahead. Every value in CAN range.
inline TrackInput track_input(std::uint32_t n, double speed_kmh = 80.0) {
  return {.sequence_number = n,
          .time_ns = static_cast<std::int64_t>(n) * 10'000'000,
          .speed_kmh = speed_kmh,
          .accel_mps2 = 0.25,
          .speed_valid = true,
          .curvature_per_m = 1.0 / 600.0,
          .cant_mm = 150.0,
          .geometry_valid = true,
          .preview_distance_m = 800.0,
          .preview_curvature_per_m = 0.0,
          .preview_cant_mm = 0.0,
          .preview_valid = true};
}

// Polls `done` every millisecond until it is true or `timeout` passes. True when it became true.
template <class Predicate>
bool wait_until(Predicate done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace derail::dds::test
