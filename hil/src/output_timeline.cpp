#include "derail/hil/output_timeline.hpp"

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"

namespace derail::hil {
namespace {

// Decodes a frame of message Msg into its timeline, or counts it as rejected. A fresh receiver:
// CRC and ranges checked, the counter not.
template <class Msg>
void decode_into(const can::CanFrame& frame, double t_s, std::int64_t time_ns, std::vector<TimedMessage<Msg>>& into,
                 std::uint64_t& rejected) {
  can::E2eReceiver fresh;
  Msg m{};
  if (can::decode(frame, fresh, m).accepted()) {
    into.push_back(TimedMessage<Msg>{t_s, time_ns, m});
  } else {
    ++rejected;
  }
}

}  // namespace

OutputTimeline decode_outputs(const std::vector<candump::LoggedFrame>& output, std::int64_t origin_ns) {
  OutputTimeline tl;
  tl.status.reserve(output.size() / 4 + 1);
  for (const candump::LoggedFrame& f : output) {
    const candump::CanFrameConversion c = candump::to_can_frame(f);
    if (!c.ok()) {
      ++tl.other_frames;
      continue;
    }
    const double t_s = static_cast<double>(f.time_ns - origin_ns) * 1e-9;
    const auto into = [&](auto& timeline) { decode_into(c.frame, t_s, f.time_ns, timeline, tl.rejected_frames); };
    switch (static_cast<can::MessageId>(c.frame.id)) {
      case can::MessageId::derailment_status: into(tl.status); break;
      case can::MessageId::derailment_alert: into(tl.alerts); break;
      case can::MessageId::monitor_health: into(tl.health); break;
      case can::MessageId::derailment_criteria_a: into(tl.criteria); break;
      default: ++tl.other_frames; break;
    }
  }
  return tl;
}

}  // namespace derail::hil
