#pragma once
// The monitor's receive side: routes a frame by id to the decoder of one of the four input
// messages (kInputMessageIds), each with its own E2E receiver. Only the member of InputFrames that the frame
// carries is written, and only when the frame is accepted.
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
  std::optional<MessageId> message;  // which input the frame was for; none for unknown ids
};

class InputDecoder {
 public:
  constexpr explicit InputDecoder(std::uint8_t max_delta_counter = kDefaultMaxDeltaCounter)
      : motion_(max_delta_counter), geometry_(max_delta_counter), preview_(max_delta_counter),
        quality_(max_delta_counter) {}

  InputDecodeResult decode(const CanFrame& frame, InputFrames& state);

  const E2eReceiver& motion_receiver() const { return motion_; }
  const E2eReceiver& geometry_receiver() const { return geometry_; }
  const E2eReceiver& preview_receiver() const { return preview_; }
  const E2eReceiver& quality_receiver() const { return quality_; }
  std::uint64_t unknown_id_count() const { return unknown_ids_; }
  // All rejects of all inputs, including unknown ids (MH_RejectedFrames).
  std::uint64_t total_reject_count() const;

 private:
  E2eReceiver motion_;
  E2eReceiver geometry_;
  E2eReceiver preview_;
  E2eReceiver quality_;
  std::uint64_t unknown_ids_ = 0;
};

}  // namespace derail::can
