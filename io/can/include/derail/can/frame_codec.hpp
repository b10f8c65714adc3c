#pragma once
// Message-level codec driven by the signal table: physical values in signal order <-> frame,
// with the E2E header (CRC-8H2F over bytes 1..7 and the Data ID, alive counter in bits 8..11).
// Typed messages (message_codec.hpp) are built on this.
#include <array>
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/encode_status.hpp"
#include "derail/can/reject_reason.hpp"
#include "derail/can/signal_descriptor.hpp"

namespace derail::can {

// One physical value per signal, indexed like MessageDescriptor::signals. E2E slots are ignored
// on encode and hold the received CRC and counter on decode.
using PhysicalValues = std::array<double, kMaxSignalsPerMessage>;

struct EncodeResult {
  CanFrame frame;
  EncodeStatus status = EncodeStatus::ok;  // worst over all signals
  std::uint8_t clamped_signals = 0;        // how many signals were clamped or not finite
};

// E2E CRC of a frame's payload: CRC-8H2F over data[1..dlc-1], then the Data ID.
std::uint8_t e2e_crc(const CanFrame& frame, std::uint8_t data_id);

// Packs the values, the counter (taken mod 16) and the CRC into a frame of message.id/dlc.
EncodeResult encode_frame(const MessageDescriptor& message, const PhysicalValues& values, std::uint8_t counter);

// Stateless checks in the order of RejectReason: id, DLC, CRC, then every signal's range.
// Counter sequence is the receiver's business (e2e_receiver.hpp). On success fills values
// (and counter); on a reject leaves them untouched.
RejectReason decode_frame(const MessageDescriptor& message, const CanFrame& frame, PhysicalValues& values,
                          std::uint8_t& counter);

}  // namespace derail::can
