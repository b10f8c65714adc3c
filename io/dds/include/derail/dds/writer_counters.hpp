#pragma once
// What a writer has seen, kept by Cyclone's listener threads.
#include <cstdint>

namespace derail::dds {

struct WriterCounters {
  std::uint32_t samples_written = 0;
  std::uint32_t write_failures = 0;
  std::uint32_t deadline_missed = 0;   // offered deadline missed: we wrote too late
  std::uint32_t readers_matched = 0;   // now
  std::uint32_t incompatible_qos = 0;  // readers whose request our offer does not satisfy
};

}  // namespace derail::dds
