#pragma once
// Generic Intel (little-endian, DBC `@1`) signal packing for any start|length up to 64 bits,
// signed (two's complement) or unsigned, and the conversion between raw and physical values.
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/can/encode_status.hpp"
#include "derail/can/signal_descriptor.hpp"

namespace derail::can {

// The 8 data bytes as one little-endian word: DBC Intel bit n is bit n of this word.
std::uint64_t load_payload(const CanFrame& frame);
void store_payload(std::uint64_t payload, CanFrame& frame);

// Writes the low `length` bits of raw (two's complement for negative values) at start_bit.
// Bits outside the field are kept. Requires 1 <= length and start_bit + length <= 64.
std::uint64_t pack_bits(std::uint64_t payload, unsigned start_bit, unsigned length, std::int64_t raw);
// Reads `length` bits at start_bit; sign-extends when is_signed.
std::int64_t unpack_bits(std::uint64_t payload, unsigned start_bit, unsigned length, bool is_signed);

struct RawValue {
  std::int64_t raw = 0;
  EncodeStatus status = EncodeStatus::ok;
};

// Physical -> raw, rounded to the nearest step and clamped into the signal's range.
// NaN gives the range minimum and not_finite; +-inf clamps. Never undefined behaviour.
RawValue physical_to_raw(const SignalDescriptor& signal, double physical);
double raw_to_physical(const SignalDescriptor& signal, std::int64_t raw);
bool raw_in_range(const SignalDescriptor& signal, std::int64_t raw);

}  // namespace derail::can
