#include "derail/m7/mps2_watchdog.hpp"

namespace derail::m7::mps2_watchdog {
namespace {

std::atomic<std::uint32_t> misses{0};

volatile std::uint32_t& reg(std::uint32_t offset) { return *reinterpret_cast<volatile std::uint32_t*>(kBase + offset); }

// Every write goes through the lock: a stray store cannot reload or stop the watchdog.
void write_unlocked(std::uint32_t offset, std::uint32_t value) {
  reg(kLock) = kUnlockKey;
  reg(offset) = value;
  reg(kLock) = 0;
}

}  // namespace

void start(std::uint32_t load_counts) {
  reg(kLock) = kUnlockKey;
  reg(kLoad) = load_counts;
  reg(kIntClr) = 1;
  reg(kControl) = kControlInten | kControlResen;
  reg(kLock) = 0;
}

void kick() { write_unlocked(kIntClr, 1); }

void stop() { write_unlocked(kControl, 0); }

bool on_timeout() {
  if ((reg(kRis) & 1u) == 0) return false;
  // The interrupt stays set: clearing it would reload the counter and disarm the reset stage.
  misses.store(misses.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  return true;
}

const std::atomic<std::uint32_t>& missed_deadlines() { return misses; }

}  // namespace derail::m7::mps2_watchdog
