#pragma once
// The CAN edge of the inputs: a received frame routed, E2E-checked and range-checked by the codec
// (can::InputDecoder), then as the monitor takes it: an InputSample in SI units (km/h and mm
// converted here). No heap, no exceptions.
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/input_decoder.hpp"
#include "derail/monitor/input_sample.hpp"

namespace derail::monitor {

// What a received frame is to the monitor.
enum class CanInput : std::uint8_t {
  sample,        // an input, accepted: `sample` is set from it
  rejected,      // the codec rejected it (unknown id, DLC, E2E, range): a refused input
  not_an_input,  // a paired channel's record frame: neither (check_frames.hpp takes it apart)
};

class CanInputEdge {
 public:
  // `sample` is set for CanInput::sample and empty otherwise.
  CanInput decode(const can::CanFrame& frame, InputSample& sample);
  const can::InputDecoder& decoder() const { return decoder_; }

 private:
  can::InputDecoder decoder_;
  can::InputFrames decoded_;
};

}  // namespace derail::monitor
