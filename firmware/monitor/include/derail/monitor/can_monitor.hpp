#pragma once
// The monitor on a CAN bus: the transport-free Monitor with its CAN edges, frames in and frames
// out (the inputs decoded by CanInputEdge, the outputs made from the tick's report by
// CanOutputSchedule). What the loop body (monitor_loop.hpp) and the CAN tests drive. No heap after
// construction, no exceptions.
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/monitor/can_input_edge.hpp"
#include "derail/monitor/can_output_schedule.hpp"
#include "derail/monitor/loop_core.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::monitor {

class CanMonitor final : public LoopCore {
 public:
  // `map` may be null (no prediction ahead); it must outlive the monitor.
  CanMonitor(const MonitorSettings& settings, const CurvingMap* map) : monitor_(settings, map) {}

  // A received frame, before the tick that consumes it.
  void receive(const can::CanFrame& frame, std::int64_t rx_ns) override;
  // An input another transport delivered (the DDS port), before the tick that consumes it.
  void receive(const InputSample& sample, std::int64_t rx_ns) override { monitor_.receive(sample, rx_ns); }
  // Not paired: another channel's record means nothing here (and is not an input).
  void receive(const ChannelCheck& /*record*/, std::int64_t /*rx_ns*/) override {}
  void set_runtime_status(const RuntimeStatus& s) override { monitor_.set_runtime_status(s); }

  // One tick at now_ns; the frames to send are written to `out`.
  const TickReport& tick(std::int64_t now_ns, TickFrames& out) override;

  Monitor& monitor() { return monitor_; }
  const Monitor& monitor() const { return monitor_; }
  const MonitorCounters& counters() const override { return monitor_.counters(); }
  const TickReport& report() const override { return monitor_.report(); }
  std::span<const ChannelCheck> records_sent() const override { return {}; }
  const model::Vehicle& vehicle() const { return monitor_.vehicle(); }
  const QualityInForce& quality() const { return monitor_.quality(); }
  bool model_fault_latched() const { return monitor_.model_fault_latched(); }
  const can::InputDecoder& decoder() const { return input_.decoder(); }

 private:
  Monitor monitor_;
  CanInputEdge input_;
  CanOutputSchedule output_;
  InputSample sample_;
};

}  // namespace derail::monitor
