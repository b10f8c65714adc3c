#include "derail/m7/systick_clock.hpp"

#include "derail/monitor/monitor.hpp"

namespace derail::m7 {
namespace {

struct SysTick {
  volatile std::uint32_t ctrl;  // 0xE000E010: ENABLE 0, TICKINT 1, CLKSOURCE 2 (core clock), COUNTFLAG 16
  volatile std::uint32_t load;  // reload value (24 bits)
  volatile std::uint32_t val;   // current value, counting down
  volatile std::uint32_t calib;
};
SysTick& systick() { return *reinterpret_cast<SysTick*>(0xE000E010u); }

constexpr std::int64_t kPeriod_ns = monitor::Monitor::kTick_ns;

}  // namespace

SysTickClock::SysTickClock(std::uint32_t core_hz)
    : reload_(core_hz / static_cast<std::uint32_t>(1'000'000'000 / kPeriod_ns) - 1), core_hz_(core_hz) {}

void SysTickClock::start() {
  systick().ctrl = 0;
  systick().load = reload_ & 0xFFFFFFu;
  systick().val = 0;
  systick().ctrl = 0x7u;  // core clock, interrupt, enable
}

std::int64_t SysTickClock::within_period_ns() const {
  const std::uint32_t counted = reload_ - (systick().val & 0xFFFFFFu);
  return static_cast<std::int64_t>(counted) * 1'000'000'000 / core_hz_;
}

std::int64_t SysTickClock::now_ns() const {
  // A period that ends between the two reads shows as a short count: read until stable.
  for (;;) {
    const std::uint32_t p = periods_.load(std::memory_order_acquire);
    const std::int64_t in = within_period_ns();
    if (periods_.load(std::memory_order_acquire) == p) return static_cast<std::int64_t>(p) * kPeriod_ns + in;
  }
}

bool SysTickClock::next_tick(monitor::TickTiming& timing) {
  std::uint32_t p = periods_.load(std::memory_order_acquire);
  while (p == handled_) {
    asm volatile("wfi" ::: "memory");
    p = periods_.load(std::memory_order_acquire);
  }
  const std::uint32_t missed = p - handled_ - 1;
  overruns_ += missed;
  handled_ = p;
  timing = monitor::TickTiming{};
  timing.now_ns = static_cast<std::int64_t>(p) * kPeriod_ns;
  timing.wake_latency_ns = within_period_ns();
  timing.overrun = missed > 0;
  timing.overruns = overruns_;
  tick_start_ns_ = timing.now_ns;
  return true;
}

std::int64_t SysTickClock::elapsed_in_tick_ns() const { return now_ns() - tick_start_ns_; }

}  // namespace derail::m7
