#include "derail/can/e2e_receiver.hpp"

namespace derail::can {

CounterCheck E2eReceiver::check(std::uint8_t counter) const {
  if (!has_reference_) return {};
  const auto delta = static_cast<std::uint8_t>((counter + kCounterModulo - last_counter_) % kCounterModulo);
  if (delta == 0) return {RejectReason::counter_repeated, 0};
  if (delta > max_delta_counter_) return {RejectReason::counter_skipped, 0};
  return {RejectReason::none, static_cast<std::uint8_t>(delta - 1)};
}

void E2eReceiver::accept(std::uint8_t counter, std::uint8_t lost_frames) {
  has_reference_ = true;
  last_counter_ = static_cast<std::uint8_t>(counter % kCounterModulo);
  ++accepted_;
  lost_frames_ += lost_frames;
}

void E2eReceiver::reject(RejectReason reason, std::uint8_t counter) {
  const auto index = static_cast<std::size_t>(reason);
  if (reason == RejectReason::none || index >= rejects_.size()) return;
  ++rejects_[index];
  if (reason == RejectReason::counter_skipped) {
    last_counter_ = static_cast<std::uint8_t>(counter % kCounterModulo);  // re-synchronise
  }
}

std::uint64_t E2eReceiver::reject_count(RejectReason reason) const {
  const auto index = static_cast<std::size_t>(reason);
  return index < rejects_.size() ? rejects_[index] : 0;
}

std::uint64_t E2eReceiver::total_reject_count() const {
  std::uint64_t total = 0;
  for (const std::uint64_t n : rejects_) total += n;
  return total;
}

}  // namespace derail::can
