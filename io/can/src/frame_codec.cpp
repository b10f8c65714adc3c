#include "derail/can/frame_codec.hpp"

#include <span>

#include "derail/can/crc8_h2f.hpp"
#include "derail/can/signal_codec.hpp"

namespace derail::can {

std::uint8_t e2e_crc(const CanFrame& frame, std::uint8_t data_id) {
  const std::size_t dlc = frame.dlc <= frame.data.size() ? frame.dlc : frame.data.size();
  const std::span<const std::uint8_t> payload =
      dlc > 1 ? std::span<const std::uint8_t>(frame.data).subspan(1, dlc - 1) : std::span<const std::uint8_t>{};
  std::uint8_t reg = crc8_h2f_update(kCrc8H2fInit, payload);
  const std::uint8_t id_byte[1] = {data_id};
  reg = crc8_h2f_update(reg, id_byte);
  return static_cast<std::uint8_t>(reg ^ kCrc8H2fXorOut);
}

EncodeResult encode_frame(const MessageDescriptor& message, const PhysicalValues& values, std::uint8_t counter) {
  EncodeResult result;
  result.frame.id = message.id;
  result.frame.dlc = message.dlc;
  std::uint64_t payload = 0;
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const SignalDescriptor& s = message.signals[i];
    std::int64_t raw = 0;
    if (s.role == SignalRole::e2e_counter) {
      raw = counter % 16;
    } else if (s.role == SignalRole::data) {
      const RawValue r = physical_to_raw(s, values[i]);
      raw = r.raw;
      if (r.status != EncodeStatus::ok) {
        result.status = worst(result.status, r.status);
        ++result.clamped_signals;
      }
    }  // the CRC is filled in last, over the finished payload
    payload = pack_bits(payload, s.start_bit, s.length, raw);
  }
  store_payload(payload, result.frame);
  result.frame.data[0] = e2e_crc(result.frame, message.e2e_data_id);
  return result;
}

RejectReason decode_frame(const MessageDescriptor& message, const CanFrame& frame, PhysicalValues& values,
                          std::uint8_t& counter) {
  if (frame.id != message.id) return RejectReason::unknown_id;
  if (frame.dlc != message.dlc) return RejectReason::wrong_dlc;
  if (frame.data[0] != e2e_crc(frame, message.e2e_data_id)) return RejectReason::crc_mismatch;
  const std::uint64_t payload = load_payload(frame);
  PhysicalValues decoded{};
  std::uint8_t rx_counter = 0;
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const SignalDescriptor& s = message.signals[i];
    const std::int64_t raw = unpack_bits(payload, s.start_bit, s.length, s.is_signed);
    if (!raw_in_range(s, raw)) return RejectReason::signal_out_of_range;
    if (s.role == SignalRole::e2e_counter) rx_counter = static_cast<std::uint8_t>(raw);
    decoded[i] = raw_to_physical(s, raw);
  }
  values = decoded;
  counter = rx_counter;
  return RejectReason::none;
}

}  // namespace derail::can
