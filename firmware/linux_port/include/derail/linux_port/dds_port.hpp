#pragma once
// The monitor on DDS: the bridge's input samples as a source (the 200 Hz side of its lock-free
// ring), each tick's report made into samples and handed back to it for publishing
// (dds_bridge.hpp, dds_samples.hpp). Used alone, or as
// the fallback input beside CAN (monitor_loop.hpp). A paired channel's records go both ways
// through it when the bridge carries them (DdsBridge::open_pair: a pair without CAN).
#include "derail/linux_port/cycle_histogram.hpp"
#include "derail/linux_port/dds_bridge.hpp"
#include "derail/monitor/frame_port.hpp"

namespace derail::linux_port {

class DdsPort final : public monitor::FrameSource, public monitor::FrameSink {
 public:
  // `cycle`: the loop's cycle times, whose percentiles go into the 1 Hz health sample.
  DdsPort(DdsBridge& bridge, const CycleHistogram& cycle) : bridge_(&bridge), cycle_(&cycle) {}
  std::size_t poll(std::int64_t now_ns, std::size_t max_inputs, monitor::FrameReceiver& to) override;
  bool degraded() const override { return false; }
  bool input_lost() const override { return bridge_->input_lost(); }
  // A full output ring is counted by the bridge (DdsBridgeCounters::output_ticks_dropped).
  void send(const monitor::TickFrames& frames, const monitor::TickContext& tick) override;
  void discard() override;
  std::uint64_t inputs_fed() const { return fed_; }
  std::uint64_t records_fed() const { return records_fed_; }

 private:
  DdsBridge* bridge_;
  const CycleHistogram* cycle_;
  std::uint64_t fed_ = 0;
  std::uint64_t records_fed_ = 0;
};

}  // namespace derail::linux_port
