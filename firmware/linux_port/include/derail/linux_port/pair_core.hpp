#pragma once
// The core `derail monitor` and `derail replay` run, by the pair's channel ([pair] channel or
// --channel): a monitor alone, channel a (the master) or channel b (the checker) of a two-channel
// pair (docs/safety.md). Owns it; the loop body runs it as a LoopCore.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/cross_check.hpp"
#include "derail/monitor/paired_can_monitor.hpp"

namespace derail::linux_port {

class PairCore {
 public:
  // channel "" alone, "a" or "b" (checked by the configuration's reader and the command line).
  PairCore(std::string_view channel, const monitor::MonitorSettings& settings, const monitor::CurvingMap* map,
           const monitor::CrossCheckConfig& config);

  monitor::LoopCore& core() { return *core_; }
  const monitor::LoopCore& core() const { return *core_; }
  // The paired channel, or null for a monitor alone.
  const monitor::PairedCanMonitor* paired() const { return paired_; }
  // The ids a bus filter lets in for it: the inputs, and a paired channel's other channel's records.
  std::vector<std::uint32_t> receive_ids() const;

 private:
  std::unique_ptr<monitor::CanMonitor> alone_;
  std::unique_ptr<monitor::CanMasterMonitor> master_;
  std::unique_ptr<monitor::CanCheckerMonitor> checker_;
  monitor::LoopCore* core_ = nullptr;
  monitor::PairedCanMonitor* paired_ = nullptr;
};

// "channel a (master)" / "channel b (checker)".
std::string channel_words(monitor::PairRole role);
// The pair's state for a run's summary: records exchanged, ticks agreed, the verdict (its cause
// and tick), records refused and the frames that were not a paired channel's inputs.
std::string pair_summary(const monitor::PairedCanMonitor& paired);

}  // namespace derail::linux_port
