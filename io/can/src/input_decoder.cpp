#include "derail/can/input_decoder.hpp"

#include "derail/can/frame_set.hpp"

namespace derail::can {

namespace {

// Where an input frame goes: its id and the decoder into its member of InputFrames.
struct Route {
  MessageId id;
  DecodeResult (*decode)(const CanFrame&, E2eReceiver&, InputFrames&);
};

template <auto Member>
DecodeResult decode_into(const CanFrame& frame, E2eReceiver& receiver, InputFrames& state) {
  return can::decode(frame, receiver, state.*Member);
}

// A row per input, in kInputMessageIds order (the order of the receivers).
constexpr std::array<Route, kInputMessageIds.size()> kRoutes{{
    {MessageId::vehicle_motion, &decode_into<&InputFrames::motion>},
    {MessageId::track_geometry, &decode_into<&InputFrames::geometry>},
    {MessageId::track_preview, &decode_into<&InputFrames::preview>},
    {MessageId::track_quality, &decode_into<&InputFrames::quality>},
}};

constexpr bool routes_are_the_inputs() {
  for (std::size_t i = 0; i < kRoutes.size(); ++i)
    if (static_cast<std::uint32_t>(kRoutes[i].id) != kInputMessageIds[i]) return false;
  return true;
}
static_assert(routes_are_the_inputs(), "kRoutes must route kInputMessageIds, in their order");

}  // namespace

InputDecodeResult InputDecoder::decode(const CanFrame& frame, InputFrames& state) {
  for (std::size_t i = 0; i < kRoutes.size(); ++i) {
    if (frame.id == static_cast<std::uint32_t>(kRoutes[i].id)) {
      return {kRoutes[i].decode(frame, receivers_[i], state), kRoutes[i].id};
    }
  }
  if (is_channel_check_message(frame.id)) {
    ++channel_check_frames_;
    return {{RejectReason::none, 0}, std::nullopt, true};
  }
  ++unknown_ids_;
  return {{RejectReason::unknown_id, 0}, std::nullopt};
}

std::uint64_t InputDecoder::total_reject_count() const {
  std::uint64_t total = unknown_ids_;
  for (const E2eReceiver& r : receivers_) total += r.total_reject_count();
  return total;
}

}  // namespace derail::can
