#pragma once
// The two ends of the monitor's bus as the loop body sees them, whatever the bus is: a source of
// received inputs (CAN frames, or samples of another transport in the core's words) polled once per
// tick, and a sink for each tick's output (its report, and its CAN frames). Ports implement
// them: SocketCAN, a candump log and DDS on Linux (firmware/linux_port); a CAN peripheral and a log
// read through semihosting on the microcontroller (firmware/m7). A paired channel's records
// (docs/safety.md) travel as CAN frames among the frames, or as values for a transport that
// carries them whole (DDS). Freestanding: no heap, no OS.
#include <cstddef>
#include <cstdint>
#include <span>

#include "derail/can/can_frame.hpp"
#include "derail/monitor/can_output_schedule.hpp"
#include "derail/monitor/channel_check.hpp"
#include "derail/monitor/input_sample.hpp"
#include "derail/monitor/tick_report.hpp"

namespace derail::monitor {

// Where a source delivers what it received.
class FrameReceiver {
 public:
  virtual void receive(const can::CanFrame& frame, std::int64_t rx_ns) = 0;
  virtual void receive(const InputSample& sample, std::int64_t rx_ns) = 0;
  // The other channel's record of a tick, whole (a transport that carries records as values).
  virtual void receive(const ChannelCheck& record, std::int64_t rx_ns) = 0;

 protected:
  ~FrameReceiver() = default;
};

// Protected, non-virtual destructors: the loop never owns or deletes a port, and no deleting
// destructor (which would need operator delete) is emitted.
class FrameSource {
 public:
  // Delivers the data frames received up to now_ns, at most max_frames of them (the rest waits for
  // the next tick: a babbling node cannot stretch a tick). Error frames go to the source's own
  // controller state. Returns the number of data frames delivered.
  virtual std::size_t poll(std::int64_t now_ns, std::size_t max_frames, FrameReceiver& to) = 0;
  // The bus as this source sees it: error passive, bus-off or link down (DS_Flags bit 6).
  virtual bool degraded() const = 0;
  // The input has been lost as a whole (DDS: no writer, deadline missed; DS_Flags bit 7).
  virtual bool input_lost() const { return false; }
  // Drops whatever waits, unread (a fallback input while the primary one is in use, so it never
  // holds old frames when it takes over).
  virtual void discard() {}

 protected:
  ~FrameSource() = default;
};

// What the loop tells a sink about the tick whose frames it sends.
struct TickContext {
  std::int64_t time_ns = 0;
  std::uint64_t tick = 0;
  bool has_health = false;             // the 1 Hz health is due (the frames include MonitorHealth)
  const TickReport* report = nullptr;  // the tick's report (the frames are made from it)
  // A paired channel's records of this period, to publish (their CAN frames are among the
  // frames); empty for a monitor alone. Valid during send().
  std::span<const ChannelCheck> records{};
};

class FrameSink {
 public:
  virtual void send(const TickFrames& frames, const TickContext& tick) = 0;
  // Frames the sink could not send (queue full, link down).
  virtual std::uint64_t dropped() const { return 0; }

 protected:
  ~FrameSink() = default;
};

}  // namespace derail::monitor
