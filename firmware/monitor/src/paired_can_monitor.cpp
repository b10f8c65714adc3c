#include "derail/monitor/paired_can_monitor.hpp"

#include "derail/can/frame_set.hpp"

namespace derail::monitor {

PairedCanMonitor::PairedCanMonitor(const MonitorSettings& settings, const CurvingMap* map, PairRole role)
    : monitor_(settings, map), assembler_(other_role(role)), role_(role) {}

void PairedCanMonitor::receive(const can::CanFrame& frame, std::int64_t /*rx_ns*/) {
  ChannelCheck record;
  switch (assembler_.accept(frame, record)) {
    case CheckFrameResult::complete:
      ++pair_counters_.records_received;
      on_record(record);
      return;
    case CheckFrameResult::refused: channel().refuse_record(); return;
    case CheckFrameResult::pending: return;
    case CheckFrameResult::not_a_check_frame: break;
  }
  if (!can::is_input_message(frame.id)) {
    ++pair_counters_.not_inputs;
    return;
  }
  switch (input_.decode(frame, sample_)) {
    case CanInput::sample: channel().receive(sample_); break;
    case CanInput::rejected: channel().refuse(); break;
    case CanInput::not_an_input: ++pair_counters_.not_inputs; break;
  }
}

void PairedCanMonitor::receive(const InputSample& sample, std::int64_t /*rx_ns*/) { channel().receive(sample); }

void PairedCanMonitor::receive(const ChannelCheck& record, std::int64_t /*rx_ns*/) {
  ++pair_counters_.records_received;
  on_record(record);
}

void PairedCanMonitor::send_record(TickFrames& out) {
  // The record of the tick the pair failed at still goes out (the other channel then sees the
  // difference itself); none after it.
  const PairVerdict& v = channel().verdict();
  if (v.failed() && v.tick != channel().record().tick) return;
  const CheckFrames made = make_check_frames(role_, channel().record());
  if (!made.ok || sent_count_ == sent_.size() ||
      out.frame.size() - static_cast<std::size_t>(out.count) < made.frames.size()) {
    ++pair_counters_.records_not_sent;
    return;
  }
  for (const can::CanFrame& f : made.frames) out.frame[static_cast<std::size_t>(out.count++)] = f;
  sent_[sent_count_++] = channel().record();
  ++pair_counters_.records_sent;
}

void CanMasterMonitor::on_record(const ChannelCheck& record) {
  if (heard_count_ == kHeardRecords) {
    channel_.refuse_record();
    return;
  }
  heard_[heard_count_++] = record;
}

const TickReport& CanMasterMonitor::tick(std::int64_t /*now_ns*/, TickFrames& out) {
  out.count = 0;
  begin_sending();
  report_ = channel_.tick();
  for (std::size_t i = 0; i < heard_count_; ++i) channel_.on_checker_record(heard_[i]);
  heard_count_ = 0;
  apply_pair_verdict(channel_.verdict(), config_, report_);
  output_.frames(report_, out);
  send_record(out);
  monitor_.count_sent(static_cast<std::uint64_t>(out.count));
  return report_;
}

void CanCheckerMonitor::on_record(const ChannelCheck& record) {
  if (waiting_count_ == kWaitingRecords) {
    channel_.refuse_record();
    return;
  }
  waiting_[waiting_count_++] = Waiting{record, 0};
}

const TickReport& CanCheckerMonitor::tick(std::int64_t /*now_ns*/, TickFrames& out) {
  out.count = 0;
  begin_sending();
  channel_.on_period();  // first: a record that comes in this period is in time
  std::size_t ran = 0;
  // At most what one period sends: a checker catching up after a stall sends every record it
  // makes, a few ticks a period, rather than make records it cannot send.
  for (; ran < waiting_count_ && ran < kRecordsPerPeriod; ++ran) {
    Waiting& w = waiting_[ran];
    if (channel_.pending().size() < w.record.input_count && w.periods == 0) break;  // its inputs may follow
    report_ = channel_.on_master_record(w.record);
    send_record(out);
  }
  for (std::size_t i = ran; i < waiting_count_; ++i) {
    waiting_[i - ran] = waiting_[i];
    ++waiting_[i - ran].periods;
  }
  waiting_count_ -= ran;
  apply_pair_verdict(channel_.verdict(), config_, report_);
  monitor_.count_sent(static_cast<std::uint64_t>(out.count));
  return report_;
}

}  // namespace derail::monitor
