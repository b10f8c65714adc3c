#pragma once
// The loop body around the monitor, once for every port: wait for the tick (TickClock), take the
// inputs from the ports, run one monitor tick, send its frames to every sink, measure the cycle.
// `derail monitor`, `derail replay` and the microcontroller image differ only in the clock and the
// ports they pass in. Freestanding: no heap, no OS call.
//
// Inputs: the primary source (CAN, or the log) and optionally a fallback (DDS). The fallback is the
// input when there is no primary, or while the primary has delivered no input frame for kPrimarySilent_ns
// (CAN has priority; while it is in use, the fallback's frames are dropped unread). At most
// kMaxFramesPerTick frames a tick from a source. The runtime status the monitor reports (DS_Flags
// bits 6-8, MonitorHealth) comes from here.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "derail/monitor/frame_port.hpp"
#include "derail/monitor/loop_core.hpp"
#include "derail/monitor/tick_clock.hpp"

namespace derail::monitor {

struct MonitorLoopPorts {
  FrameSource* primary = nullptr;   // CAN, or a replayed log
  FrameSource* fallback = nullptr;  // DDS: the input alone, or while the primary is silent
  std::array<FrameSink*, 2> sinks{};
};

struct MonitorLoopCounters {
  std::uint64_t frames_from_primary = 0;
  std::uint64_t frames_from_fallback = 0;
};

class MonitorLoop final : private FrameReceiver {
 public:
  // 204 800 frames/s: over 20x a saturated 1 Mbit/s bus.
  static constexpr std::size_t kMaxFramesPerTick = 1024;
  // The speed's staleness limit: a primary input this silent lets the fallback in.
  static constexpr std::int64_t kPrimarySilent_ns = 100'000'000;

  MonitorLoop(LoopCore& monitor, TickClock& clock, const MonitorLoopPorts& ports);

  // One loop body. False once the clock has ended the run (nothing was ticked then).
  bool step();
  // A board's count of tick deadlines missed (its watchdog's early-warning interrupt writes it):
  // from the first one on, MH_Fault is tick_deadline_missed. None where nothing watches the ticks.
  void watch_deadlines(const std::atomic<std::uint32_t>* missed) { missed_deadlines_ = missed; }

  const TickReport& report() const { return monitor_->report(); }
  const TickFrames& frames() const { return frames_; }
  const TickTiming& timing() const { return timing_; }
  const MonitorLoopCounters& counters() const { return counters_; }
  // The cycle time of the last step (its tick and sends), as the clock measures it.
  std::int64_t last_cycle_ns() const { return last_cycle_ns_; }

 private:
  void receive(const can::CanFrame& frame, std::int64_t rx_ns) override;
  void receive(const InputSample& sample, std::int64_t rx_ns) override { monitor_->receive(sample, rx_ns); }
  void receive(const ChannelCheck& record, std::int64_t rx_ns) override { monitor_->receive(record, rx_ns); }

  LoopCore* monitor_;
  TickClock* clock_;
  const std::atomic<std::uint32_t>* missed_deadlines_ = nullptr;
  MonitorLoopPorts ports_;
  TickTiming timing_;
  TickFrames frames_;
  RuntimeStatus runtime_;
  MonitorLoopCounters counters_;
  std::int64_t last_primary_input_ns_ = INT64_MIN / 2;
  std::size_t primary_inputs_ = 0;  // input frames of the primary's last poll
  std::int64_t cycle_max_since_health_ns_ = 0;
  std::int64_t last_cycle_ns_ = 0;
};

}  // namespace derail::monitor
