#pragma once
// Typed encode/decode of every message of the frame set.
//
// encode(msg): physical -> frame with E2E; out-of-range values are clamped and reported.
// decode(frame, receiver, out): checks id, DLC, CRC, signal ranges and the alive counter (in
// that order). Only when every check passes are `out` and `receiver` updated; a rejected frame
// leaves `out` untouched and only counts the reject in `receiver` (plus the re-synchronisation
// on counter_skipped described in e2e_receiver.hpp). No exceptions, no allocation.
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/e2e_receiver.hpp"
#include "derail/can/frame_codec.hpp"
#include "derail/can/messages.hpp"
#include "derail/can/reject_reason.hpp"

namespace derail::can {

struct DecodeResult {
  RejectReason reason = RejectReason::none;
  std::uint8_t lost_frames = 0;  // frames missing before this accepted one
  constexpr bool accepted() const { return reason == RejectReason::none; }
};

EncodeResult encode(const VehicleMotion& msg);
EncodeResult encode(const TrackGeometry& msg);
EncodeResult encode(const TrackPreview& msg);
EncodeResult encode(const TrackQuality& msg);
EncodeResult encode(const DerailmentStatus& msg);
EncodeResult encode(const DerailmentWheelsA& msg);
EncodeResult encode(const DerailmentWheelsB& msg);
EncodeResult encode(const AxleForces& msg);
EncodeResult encode(const DerailmentCriteriaA& msg);
EncodeResult encode(const DerailmentCriteriaB& msg);
EncodeResult encode(const DerailmentLimits& msg);
EncodeResult encode(const DerailmentAlert& msg);
EncodeResult encode(const MonitorHealth& msg);
EncodeResult encode(const TrackQualityInForce& msg);
EncodeResult encode(const ChannelCheckTick& msg);  // at the id of msg.sender's channel
EncodeResult encode(const ChannelCheckInputs& msg);
EncodeResult encode(const ChannelCheckResult& msg);

DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, VehicleMotion& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackGeometry& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackPreview& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackQuality& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentStatus& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentWheelsA& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentWheelsB& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, AxleForces& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentCriteriaA& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentCriteriaB& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentLimits& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, DerailmentAlert& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, MonitorHealth& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, TrackQualityInForce& out);
// Either channel's id; out.sender says whose frame it was.
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, ChannelCheckTick& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, ChannelCheckInputs& out);
DecodeResult decode(const CanFrame& frame, E2eReceiver& receiver, ChannelCheckResult& out);

// A sender's alive counter: next() returns 0, 1, ..., 15, 0, ...
class E2eCounter {
 public:
  std::uint8_t next() {
    const std::uint8_t c = value_;
    value_ = static_cast<std::uint8_t>((value_ + 1U) % kCounterModulo);
    return c;
  }

 private:
  std::uint8_t value_ = 0;
};

}  // namespace derail::can
