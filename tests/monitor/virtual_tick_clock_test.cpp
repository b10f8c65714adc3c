// The replay's clock: a tick every period from the first frame's time to the first tick after the
// last frame's, exactly; at the end of int64 time it saturates instead of overflowing (a log
// stamped there still gets its ticks, and the sanitizer build would catch an overflow).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "derail/monitor/monitor.hpp"
#include "derail/monitor/tick_clock.hpp"

namespace derail::monitor {
namespace {

std::vector<std::int64_t> ticks_of(std::int64_t first_ns, std::int64_t last_ns) {
  VirtualTickClock clock(first_ns, last_ns);
  std::vector<std::int64_t> t;
  for (TickTiming timing; clock.next_tick(timing) && t.size() < 100;) t.push_back(timing.now_ns);
  return t;
}

TEST(VirtualTickClock, TicksEveryPeriodToTheFirstTickAfterTheLastFrame) {
  const std::int64_t p = Monitor::kTick_ns;
  EXPECT_EQ(ticks_of(1000, 1000 + 2 * p + 1), (std::vector<std::int64_t>{1000, 1000 + p, 1000 + 2 * p, 1000 + 3 * p}));
  EXPECT_EQ(ticks_of(1000, 1000), (std::vector<std::int64_t>{1000, 1000 + p}));
}

TEST(VirtualTickClock, SaturatesAtTheEndOfInt64TimeWithoutOverflow) {
  const std::int64_t p = Monitor::kTick_ns;
  const std::int64_t first = INT64_MAX - 2 * p - 3;
  // The ticks int64 can hold: first, first + p, first + 2p (INT64_MAX - 3); the next would overflow.
  EXPECT_EQ(ticks_of(first, INT64_MAX), (std::vector<std::int64_t>{first, first + p, first + 2 * p}));
  EXPECT_EQ(ticks_of(INT64_MAX, INT64_MAX), (std::vector<std::int64_t>{INT64_MAX}));
}

}  // namespace
}  // namespace derail::monitor
