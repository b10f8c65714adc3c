#include "derail/linux_port/dds_port.hpp"

#include "derail/linux_port/dds_samples.hpp"

namespace derail::linux_port {

std::size_t DdsPort::poll(std::int64_t now_ns, std::size_t max_inputs, monitor::FrameReceiver& to) {
  std::size_t delivered = 0;
  monitor::InputSample s;
  while (delivered < max_inputs && bridge_->pop_input(s)) {
    to.receive(s, now_ns);
    ++delivered;
  }
  fed_ += delivered;
  // The other channel's records: not inputs (not counted as such), at most a ring's worth.
  monitor::ChannelCheck record;
  for (std::size_t i = 0; i < DdsBridge::kRecordRingIn && bridge_->pop_record(record); ++i) {
    to.receive(record, now_ns);
    ++records_fed_;
  }
  return delivered;
}

void DdsPort::discard() {
  monitor::InputSample s;
  while (bridge_->pop_input(s)) {}
}

void DdsPort::send(const monitor::TickFrames&, const monitor::TickContext& tick) {
  // Records on DDS only where the bridge carries them (a paired channel without CAN).
  if (bridge_->paired())
    for (const monitor::ChannelCheck& r : tick.records) (void)bridge_->push_record(r);  // a full ring: counted
  if (tick.report == nullptr || !bridge_->publishes_outputs()) return;
  const monitor::TickReport& r = *tick.report;
  const DdsStamp stamp{static_cast<std::uint32_t>(tick.tick), tick.time_ns};
  DdsOutputTick out;
  out.status = status_sample(r, stamp);
  out.alert_due = r.alert_due;
  if (r.alert_due) out.alert = alert_sample(r, stamp);
  out.health_due = r.health_due;
  if (r.health_due) {  // a pass over the histogram: only once a second
    out.health = health_sample(r, stamp);
    out.health.cycle_p50_us = cycle_->percentile_us(0.5);
    out.health.cycle_p99_us = cycle_->percentile_us(0.99);
  }
  (void)bridge_->push_outputs(out);  // a full ring is counted by the bridge
}

}  // namespace derail::linux_port
