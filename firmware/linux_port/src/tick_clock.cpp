#include "derail/linux_port/tick_clock.hpp"

#include <cerrno>
#include <ctime>

#include "derail/clocks/clocks.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::linux_port {

namespace {
constexpr std::int64_t kPeriod_ns = monitor::Monitor::kTick_ns;
}  // namespace

MonotonicTickClock::MonotonicTickClock(const std::atomic<bool>& stop, std::int64_t duration_ns)
    : stop_(stop),
      next_ns_(clocks::monotonic_ns()),
      end_ns_(duration_ns > 0 ? next_ns_ + duration_ns : INT64_MAX),
      woke_ns_(next_ns_) {}

bool MonotonicTickClock::next_tick(monitor::TickTiming& timing) {
  if (stop_.load() || next_ns_ >= end_ns_) return false;
  next_ns_ += kPeriod_ns;
  const timespec deadline = clocks::to_timespec(next_ns_);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR && !stop_.load()) {}
  woke_ns_ = clocks::monotonic_ns();
  timing.now_ns = woke_ns_;
  timing.wake_latency_ns = woke_ns_ - next_ns_;
  // Missed periods are counted and skipped, never caught up: the loop keeps its phase.
  timing.overrun = false;
  while (woke_ns_ - next_ns_ >= kPeriod_ns) {
    next_ns_ += kPeriod_ns;
    ++overruns_;
    timing.overrun = true;
  }
  timing.overruns = overruns_;
  return true;
}

std::int64_t MonotonicTickClock::elapsed_in_tick_ns() const { return clocks::monotonic_ns() - woke_ns_; }

}  // namespace derail::linux_port
