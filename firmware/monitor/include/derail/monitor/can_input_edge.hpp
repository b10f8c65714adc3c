#pragma once
// The CAN edge of the inputs: a received frame routed, E2E-checked and range-checked by the codec
// (can::InputDecoder), then as the monitor takes it: an InputSample in SI units (km/h and mm
// converted here). No heap, no exceptions.
#include "derail/can/can_frame.hpp"
#include "derail/can/input_decoder.hpp"
#include "derail/monitor/input_sample.hpp"

namespace derail::monitor {

class CanInputEdge {
 public:
  // True with `sample` set from the frame (an accepted frame of another message: an empty sample),
  // false for a frame the codec rejected.
  bool decode(const can::CanFrame& frame, InputSample& sample);
  const can::InputDecoder& decoder() const { return decoder_; }

 private:
  can::InputDecoder decoder_;
  can::InputFrames decoded_;
};

}  // namespace derail::monitor
