#pragma once
// Where the loop's ticks come from. A port's real clock (CLOCK_MONOTONIC with absolute deadlines
// on Linux, a timer on a microcontroller) waits for each deadline, counts missed periods and skips
// them (never catching up); virtual time (a replayed log) puts each tick exactly one period after
// the previous one, without waiting. The period is the monitor's (Monitor::kTick_ns).
#include <cstdint>

namespace derail::monitor {

struct TickTiming {
  std::int64_t now_ns = 0;           // the tick's time
  std::int64_t wake_latency_ns = 0;  // woke this long after the deadline (0 in virtual time)
  bool overrun = false;              // at least one period was missed before this tick
  std::uint64_t overruns = 0;        // periods missed since the start
};

// Interfaces here have protected, non-virtual destructors: the loop never owns or deletes a port,
// and no deleting destructor (which would need operator delete) is emitted.
class TickClock {
 public:
  // Waits for the next tick. False when the run is over (end of the log, a time limit, a stop).
  virtual bool next_tick(TickTiming& timing) = 0;
  // Time spent since the current tick began (the cycle time; 0 in virtual time, where the host's
  // speed must not leak into the outputs).
  virtual std::int64_t elapsed_in_tick_ns() const = 0;

 protected:
  ~TickClock() = default;
};

class VirtualTickClock final : public TickClock {
 public:
  // Ticks at first_ns, first_ns + period, ... up to and including the first tick after last_ns.
  VirtualTickClock(std::int64_t first_ns, std::int64_t last_ns);
  bool next_tick(TickTiming& timing) override;
  std::int64_t elapsed_in_tick_ns() const override { return 0; }

 private:
  std::int64_t next_ns_;
  std::int64_t end_ns_;
  bool ended_ = false;
};

}  // namespace derail::monitor
