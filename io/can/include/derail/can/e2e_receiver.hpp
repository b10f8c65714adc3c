#pragma once
// Per-message receiver state of the E2E alive counter, with reject and loss counts.
//
// Counter policy (AUTOSAR E2E Profile 2 style, fixed tolerance):
//   delta = (received - last accepted) mod 16
//   delta == 0                       -> reject counter_repeated (repeated or stuck frame)
//   delta == 1                       -> accept
//   2 <= delta <= max_delta_counter  -> accept, count delta - 1 lost frames ("OK, some lost")
//   delta >  max_delta_counter       -> reject counter_skipped, and re-synchronise on this
//                                       counter so the next in-sequence frame is accepted
//                                       (otherwise one long gap would lock the input out).
// The first frame after construction or reset() is accepted and sets the reference.
// A frame rejected for another reason (CRC, DLC, range) does not move the reference, so the
// next good frame shows the gap as lost frames.
// Note that a gap of 16 frames or more is indistinguishable from a short one: the receive age
// (firmware InputState) catches long silences.
#include <array>
#include <cstdint>

#include "derail/can/reject_reason.hpp"

namespace derail::can {

inline constexpr std::uint8_t kCounterModulo = 16;
inline constexpr std::uint8_t kDefaultMaxDeltaCounter = 2;  // tolerate one lost frame

struct CounterCheck {
  RejectReason reason = RejectReason::none;  // none, counter_repeated or counter_skipped
  std::uint8_t lost_frames = 0;              // frames missing before this one, when accepted
};

class E2eReceiver {
 public:
  // max_delta_counter is clamped to 1..15.
  constexpr explicit E2eReceiver(std::uint8_t max_delta_counter = kDefaultMaxDeltaCounter)
      : max_delta_counter_(max_delta_counter < 1    ? std::uint8_t{1}
                           : max_delta_counter > 15 ? std::uint8_t{15}
                                                    : max_delta_counter) {}

  // Classifies a received counter (0..15; higher bits ignored) without changing any state.
  CounterCheck check(std::uint8_t counter) const;

  // Records an accepted frame with its counter and the lost frames check() reported.
  void accept(std::uint8_t counter, std::uint8_t lost_frames);
  // Records a rejected frame. For counter_skipped, `counter` becomes the new reference.
  void reject(RejectReason reason, std::uint8_t counter);

  // Forget the counter reference (e.g. after bus-off); counts are kept.
  void reset_sequence() { has_reference_ = false; }

  bool has_reference() const { return has_reference_; }
  std::uint8_t last_counter() const { return last_counter_; }
  std::uint8_t max_delta_counter() const { return max_delta_counter_; }
  std::uint64_t accepted_count() const { return accepted_; }
  std::uint64_t lost_frame_count() const { return lost_frames_; }
  std::uint64_t reject_count(RejectReason reason) const;
  std::uint64_t total_reject_count() const;

 private:
  std::uint8_t max_delta_counter_;
  bool has_reference_ = false;
  std::uint8_t last_counter_ = 0;
  std::uint64_t accepted_ = 0;
  std::uint64_t lost_frames_ = 0;
  std::array<std::uint64_t, kRejectReasonCount> rejects_{};
};

}  // namespace derail::can
