#include "derail/monitor/tick_clock.hpp"

#include <cstdint>

#include "derail/monitor/monitor.hpp"

namespace derail::monitor {

namespace {
constexpr std::int64_t kLatest_ns = INT64_MAX;  // a log may be stamped up to the end of int64 time
}  // namespace

// Saturated at the end of int64 time: a log stamped there still gets its ticks, and no sum overflows.
VirtualTickClock::VirtualTickClock(std::int64_t first_ns, std::int64_t last_ns)
    : next_ns_(first_ns),
      end_ns_(last_ns > kLatest_ns - Monitor::kTick_ns ? kLatest_ns : last_ns + Monitor::kTick_ns) {}

bool VirtualTickClock::next_tick(TickTiming& timing) {
  if (ended_ || next_ns_ > end_ns_) return false;
  timing = TickTiming{};
  timing.now_ns = next_ns_;
  if (next_ns_ > kLatest_ns - Monitor::kTick_ns) {
    ended_ = true;  // the last tick int64 time can hold
  } else {
    next_ns_ += Monitor::kTick_ns;
  }
  return true;
}

}  // namespace derail::monitor
