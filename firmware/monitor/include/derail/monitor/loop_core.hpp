#pragma once
// What the loop body (monitor_loop.hpp) runs each period, whatever it is: a monitor alone on its bus
// (CanMonitor) or one channel of a two-channel pair (paired_can_monitor.hpp). Frames and samples in
// before the tick, the tick's frames out. Protected, non-virtual destructor: the loop never owns
// its core. Freestanding: no heap, no OS.
#include <cstdint>
#include <span>

#include "derail/can/can_frame.hpp"
#include "derail/monitor/can_output_schedule.hpp"
#include "derail/monitor/channel_check.hpp"
#include "derail/monitor/input_sample.hpp"
#include "derail/monitor/monitor.hpp"
#include "derail/monitor/tick_report.hpp"

namespace derail::monitor {

class LoopCore {
 public:
  // A received frame, before the tick that consumes it.
  virtual void receive(const can::CanFrame& frame, std::int64_t rx_ns) = 0;
  // An input another transport delivered (the DDS port), before the tick that consumes it.
  virtual void receive(const InputSample& sample, std::int64_t rx_ns) = 0;
  // The other channel's record, whole (DDS), before the tick that uses it; a monitor alone
  // ignores it.
  virtual void receive(const ChannelCheck& record, std::int64_t rx_ns) = 0;
  virtual void set_runtime_status(const RuntimeStatus& s) = 0;
  // One period at now_ns; the frames to send are written to `out`.
  virtual const TickReport& tick(std::int64_t now_ns, TickFrames& out) = 0;
  // The report of the last tick, and the monitor's counters.
  virtual const TickReport& report() const = 0;
  virtual const MonitorCounters& counters() const = 0;
  // The records the last tick decided to send (a paired channel's; none for a monitor alone): its
  // CAN frames were made from them, a transport of values publishes them.
  virtual std::span<const ChannelCheck> records_sent() const = 0;

 protected:
  LoopCore() = default;
  LoopCore(const LoopCore&) = default;
  LoopCore& operator=(const LoopCore&) = default;
  ~LoopCore() = default;
};

}  // namespace derail::monitor
