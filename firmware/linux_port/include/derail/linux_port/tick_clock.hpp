#pragma once
// The live loop's clock on Linux: CLOCK_MONOTONIC with absolute deadlines one period apart
// (clock_nanosleep TIMER_ABSTIME), missed periods counted and skipped, never caught up.
#include <atomic>
#include <cstdint>

#include "derail/monitor/tick_clock.hpp"

namespace derail::linux_port {

class MonotonicTickClock final : public monitor::TickClock {
 public:
  // Runs until `stop` is set or for `duration_ns` (<= 0: no limit).
  MonotonicTickClock(const std::atomic<bool>& stop, std::int64_t duration_ns);
  bool next_tick(monitor::TickTiming& timing) override;
  std::int64_t elapsed_in_tick_ns() const override;

 private:
  const std::atomic<bool>& stop_;
  std::int64_t next_ns_ = 0;
  std::int64_t end_ns_ = 0;
  std::int64_t woke_ns_ = 0;
  std::uint64_t overruns_ = 0;
};

}  // namespace derail::linux_port
