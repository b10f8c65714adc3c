#include "derail/hil/output_timeline.hpp"

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"

namespace derail::hil {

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
    can::E2eReceiver fresh;  // a fresh receiver: CRC and ranges checked, the counter not
    if (c.frame.id == static_cast<std::uint32_t>(can::MessageId::derailment_status)) {
      StatusSample s{t_s, f.time_ns, {}};
      if (can::decode(c.frame, fresh, s.status).accepted()) {
        tl.status.push_back(s);
      } else {
        ++tl.rejected_frames;
      }
    } else if (c.frame.id == static_cast<std::uint32_t>(can::MessageId::derailment_alert)) {
      AlertSample a{t_s, f.time_ns, {}};
      if (can::decode(c.frame, fresh, a.alert).accepted()) {
        tl.alerts.push_back(a);
      } else {
        ++tl.rejected_frames;
      }
    } else {
      ++tl.other_frames;
    }
  }
  return tl;
}

}  // namespace derail::hil
