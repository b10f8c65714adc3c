#include "derail/linux_port/pair_core.hpp"

#include <fmt/format.h>

#include "derail/can/frame_set.hpp"
#include "derail/monitor/check_frames.hpp"

namespace derail::linux_port {

PairCore::PairCore(std::string_view channel, const monitor::MonitorSettings& settings, const monitor::CurvingMap* map,
                   const monitor::CrossCheckConfig& config) {
  if (channel == "a") {
    master_ = std::make_unique<monitor::CanMasterMonitor>(settings, map, config);
    core_ = paired_ = master_.get();
  } else if (channel == "b") {
    checker_ = std::make_unique<monitor::CanCheckerMonitor>(settings, map, config);
    core_ = paired_ = checker_.get();
  } else {
    alone_ = std::make_unique<monitor::CanMonitor>(settings, map);
    core_ = alone_.get();
  }
}

std::vector<std::uint32_t> PairCore::receive_ids() const {
  std::vector<std::uint32_t> ids(can::kInputMessageIds.begin(), can::kInputMessageIds.end());
  if (paired_ != nullptr) {
    const auto other = static_cast<std::size_t>(monitor::other_role(paired_->role()));
    for (const can::MessageId id : can::kChannelCheckMessages[other]) ids.push_back(static_cast<std::uint32_t>(id));
  }
  return ids;
}

std::string channel_words(monitor::PairRole role) {
  return role == monitor::PairRole::master ? "channel a (master)" : "channel b (checker)";
}

std::string pair_summary(const monitor::PairedCanMonitor& p) {
  const monitor::PairVerdict& v = p.verdict();
  const monitor::PairedCanCounters& c = p.pair_counters();
  const std::string verdict =
      v.failed() ? fmt::format("FAILED: {} at tick {}", monitor::to_string(v.cause), v.tick) : std::string("agree");
  return fmt::format(
      "pair: {}: {} records received, {} sent, {} ticks agreed, {}; {} records refused, {} frames not inputs\n",
      channel_words(p.role()), c.records_received, c.records_sent, v.agreed_ticks, verdict,
      p.assembler().counters().records_refused, c.not_inputs);
}

}  // namespace derail::linux_port
