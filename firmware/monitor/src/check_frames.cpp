#include "derail/monitor/check_frames.hpp"

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"

namespace derail::monitor {
namespace {

// The position of `id` among the record frames of `role`, or -1.
int index_of(PairRole role, std::uint32_t id) {
  const auto& ids = can::kChannelCheckMessages[static_cast<std::size_t>(role)];
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (static_cast<std::uint32_t>(ids[i]) == id) return static_cast<int>(i);
  return -1;
}

std::uint8_t counter_of(std::uint32_t tick) { return static_cast<std::uint8_t>(tick % can::kCounterModulo); }

// The codec's stateless checks (id, DLC, CRC, ranges): a fresh receiver, since the records' sequence is judged by
// their tick numbers, not by the frames' counters.
template <class Msg>
bool decode_fresh(const can::CanFrame& frame, Msg& out) {
  can::E2eReceiver fresh;
  return can::decode(frame, fresh, out).accepted();
}

}  // namespace

CheckFrames make_check_frames(PairRole role, const ChannelCheck& r) {
  CheckFrames out;
  if (r.input_count > kMaxCheckInputCount || r.previous_input_count > kMaxCheckInputCount) return out;
  const std::uint8_t counter = counter_of(r.tick);
  const auto low = static_cast<std::uint16_t>(r.report_hash & 0xFFFFU);
  const auto high = static_cast<std::uint16_t>(r.report_hash >> 16U);
  out.frames[0] =
      can::encode(can::ChannelCheckTick{role, r.input_count, r.previous_input_count, r.tick, counter}).frame;
  out.frames[1] = can::encode(can::ChannelCheckInputs{role, r.inputs_digest, low, counter}).frame;
  out.frames[2] = can::encode(can::ChannelCheckResult{role, high, r.state_hash, counter}).frame;
  out.ok = true;
  return out;
}

int CheckFrameAssembler::decode(std::size_t index, const can::CanFrame& frame) {
  switch (index) {
    case 0: {
      can::ChannelCheckTick m;
      if (!decode_fresh(frame, m)) return -1;
      partial_.tick = m.tick;
      partial_.input_count = m.input_count;
      partial_.previous_input_count = m.previous_input_count;
      return m.counter;
    }
    case 1: {
      can::ChannelCheckInputs m;
      if (!decode_fresh(frame, m)) return -1;
      partial_.inputs_digest = m.inputs_digest;
      partial_.report_hash = (partial_.report_hash & 0xFFFF0000U) | m.report_hash_low;
      return m.counter;
    }
    default: {
      can::ChannelCheckResult m;
      if (!decode_fresh(frame, m)) return -1;
      partial_.report_hash = (partial_.report_hash & 0xFFFFU) | (std::uint32_t{m.report_hash_high} << 16U);
      partial_.state_hash = m.state_hash;
      return m.counter;
    }
  }
}

void CheckFrameAssembler::drop_record(int counter) {
  ++counters_.records_refused;
  dropped_ = static_cast<std::uint16_t>(dropped_ | (counter < 0 ? 0xFFFFU : 1U << static_cast<unsigned>(counter)));
  next_ = 0;
}

CheckFrameResult CheckFrameAssembler::drop(std::uint64_t& cause, int counter) {
  ++cause;
  drop_record(counter);
  return CheckFrameResult::refused;
}

CheckFrameResult CheckFrameAssembler::accept(const can::CanFrame& frame, ChannelCheck& out) {
  const int found = index_of(sender_, frame.id);
  if (found < 0) return CheckFrameResult::not_a_check_frame;
  const auto index = static_cast<std::size_t>(found);
  if (index == 0 && next_ != 0) {  // the next record began before this one was complete
    ++counters_.overtaken;
    drop_record(counter_);
  }
  const int counter = decode(index, frame);
  if (counter >= 0) return continue_record(index, counter, out);
  ++counters_.bad_frames;
  if (next_ != 0) {
    drop_record(counter_);  // the open record
  } else if (index == 0 || dropped_ == 0) {
    drop_record(-1);  // its own record, whose counter cannot be trusted
  }                   // else a frame of a record already dropped
  return CheckFrameResult::refused;
}

CheckFrameResult CheckFrameAssembler::continue_record(std::size_t index, int counter, ChannelCheck& out) {
  if (index == 0) {
    if (counter != counter_of(partial_.tick)) return drop(counters_.counter_mismatch, -1);
    counter_ = counter;
    next_ = 1;
    return CheckFrameResult::pending;
  }
  if (next_ == 0) {  // no record open: a frame of one already dropped, or one whose first frame never came
    if (already_dropped(counter)) return CheckFrameResult::refused;
    return drop(counters_.out_of_order, counter);
  }
  if (index != next_) return drop(counters_.out_of_order, counter_);
  if (counter != counter_) return drop(counters_.counter_mismatch, counter_);
  if (index + 1 < can::kChannelCheckMessages[0].size()) {
    next_ = index + 1;
    return CheckFrameResult::pending;
  }
  next_ = 0;
  dropped_ = 0;
  ++counters_.records;
  out = partial_;
  return CheckFrameResult::complete;
}

}  // namespace derail::monitor
