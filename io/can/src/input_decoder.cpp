#include "derail/can/input_decoder.hpp"

#include "derail/can/frame_set.hpp"

namespace derail::can {

InputDecodeResult InputDecoder::decode(const CanFrame& frame, InputFrames& state) {
  switch (frame.id) {
    case static_cast<std::uint32_t>(MessageId::vehicle_motion):
      return {can::decode(frame, motion_, state.motion), MessageId::vehicle_motion};
    case static_cast<std::uint32_t>(MessageId::track_geometry):
      return {can::decode(frame, geometry_, state.geometry), MessageId::track_geometry};
    case static_cast<std::uint32_t>(MessageId::track_preview):
      return {can::decode(frame, preview_, state.preview), MessageId::track_preview};
    case static_cast<std::uint32_t>(MessageId::track_quality):
      return {can::decode(frame, quality_, state.quality), MessageId::track_quality};
    default:
      ++unknown_ids_;
      return {{RejectReason::unknown_id, 0}, std::nullopt};
  }
}

std::uint64_t InputDecoder::total_reject_count() const {
  return motion_.total_reject_count() + geometry_.total_reject_count() +
         preview_.total_reject_count() + quality_.total_reject_count() + unknown_ids_;
}

}  // namespace derail::can
