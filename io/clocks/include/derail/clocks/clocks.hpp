// The POSIX clocks as int64 nanoseconds, and absolute-time sleeping: what the 200 Hz loop, the
// HIL replayer and the latency bench schedule by. Header-only; no allocation, no exceptions.
#pragma once

#include <cerrno>
#include <cstdint>
#include <ctime>

namespace derail::clocks {

inline std::int64_t now_ns(clockid_t clock) noexcept {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
inline std::int64_t monotonic_ns() noexcept { return now_ns(CLOCK_MONOTONIC); }
inline std::int64_t realtime_ns() noexcept { return now_ns(CLOCK_REALTIME); }

// t_ns >= 0.
inline timespec to_timespec(std::int64_t t_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  return ts;
}

// Sleeps until CLOCK_MONOTONIC reaches t_ns (TIMER_ABSTIME: no drift), again after a signal.
inline void sleep_until_monotonic_ns(std::int64_t t_ns) noexcept {
  const timespec ts = to_timespec(t_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {}
}

}  // namespace derail::clocks
