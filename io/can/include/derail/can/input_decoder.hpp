#pragma once
// The monitor's receive side: routes a frame by id to the decoder of one of the input messages
// (kInputMessageIds; the routes are a table in input_decoder.cpp), each with its own E2E receiver. Only the
// member of InputFrames that the frame carries is written, and only when the frame is accepted. A paired channel's
// record frame (is_channel_check_message) is not an input: neither accepted nor rejected, only counted apart, so
// that a peer's frames on the bus never count as rejected inputs of an unpaired monitor. Any other id is rejected
// as unknown.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "derail/can/can_frame.hpp"
#include "derail/can/e2e_receiver.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/can/messages.hpp"

namespace derail::can {

// The latest accepted value of each input message.
struct InputFrames {
  VehicleMotion motion;
  TrackGeometry geometry;
  TrackPreview preview;
  TrackQuality quality;
};

struct InputDecodeResult {
  DecodeResult result;
  std::optional<MessageId> message;  // which input the frame was for; none for unknown ids and non-inputs
  bool not_an_input = false;         // a paired channel's record frame (result none, no message)
};

class InputDecoder {
 public:
  constexpr explicit InputDecoder(std::uint8_t max_delta_counter = kDefaultMaxDeltaCounter)
      : receivers_(receivers_of(max_delta_counter)) {}

  InputDecodeResult decode(const CanFrame& frame, InputFrames& state);

  const E2eReceiver& motion_receiver() const { return receiver(MessageId::vehicle_motion); }
  const E2eReceiver& geometry_receiver() const { return receiver(MessageId::track_geometry); }
  const E2eReceiver& preview_receiver() const { return receiver(MessageId::track_preview); }
  const E2eReceiver& quality_receiver() const { return receiver(MessageId::track_quality); }
  std::uint64_t unknown_id_count() const { return unknown_ids_; }
  // Record frames of a paired channel seen (not inputs, not rejects).
  std::uint64_t channel_check_frame_count() const { return channel_check_frames_; }
  // All rejects of all inputs, including unknown ids (MH_RejectedFrames).
  std::uint64_t total_reject_count() const;

 private:
  using Receivers = std::array<E2eReceiver, kInputMessageIds.size()>;
  static constexpr Receivers receivers_of(std::uint8_t max_delta_counter) {
    Receivers r;
    r.fill(E2eReceiver(max_delta_counter));
    return r;
  }
  // The receiver of an input message (one of kInputMessageIds).
  constexpr const E2eReceiver& receiver(MessageId input) const { return receivers_[input_index(input)]; }
  static constexpr std::size_t input_index(MessageId input) {
    std::size_t i = 0;
    while (i + 1 < kInputMessageIds.size() && kInputMessageIds[i] != static_cast<std::uint32_t>(input)) ++i;
    return i;
  }

  Receivers receivers_;  // one per input, in kInputMessageIds order
  std::uint64_t unknown_ids_ = 0;
  std::uint64_t channel_check_frames_ = 0;
};

}  // namespace derail::can
