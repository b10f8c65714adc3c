#include "derail/can/signal_codec.hpp"

#include <cmath>

namespace derail::can {

namespace {
constexpr std::uint64_t field_mask(unsigned length) {
  return length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
}
}  // namespace

std::uint64_t load_payload(const CanFrame& frame) {
  std::uint64_t payload = 0;
  for (unsigned i = 0; i < frame.data.size(); ++i) {
    payload |= std::uint64_t{frame.data[i]} << (8 * i);
  }
  return payload;
}

void store_payload(std::uint64_t payload, CanFrame& frame) {
  for (unsigned i = 0; i < frame.data.size(); ++i) {
    frame.data[i] = static_cast<std::uint8_t>((payload >> (8 * i)) & 0xFFU);
  }
}

std::uint64_t pack_bits(std::uint64_t payload, unsigned start_bit, unsigned length, std::int64_t raw) {
  const std::uint64_t mask = field_mask(length) << start_bit;
  // Conversion to unsigned is modular, which is exactly two's complement truncation.
  const std::uint64_t bits = (static_cast<std::uint64_t>(raw) << start_bit) & mask;
  return (payload & ~mask) | bits;
}

std::int64_t unpack_bits(std::uint64_t payload, unsigned start_bit, unsigned length, bool is_signed) {
  const std::uint64_t mask = field_mask(length);
  std::uint64_t bits = (payload >> start_bit) & mask;
  if (is_signed && length < 64 && ((bits >> (length - 1)) & 1U) != 0) {
    bits |= ~mask;  // sign-extend
  }
  return static_cast<std::int64_t>(bits);  // modular in C++20
}

RawValue physical_to_raw(const SignalDescriptor& signal, double physical) {
  const std::int64_t lo = signal.raw_min();
  const std::int64_t hi = signal.raw_max();
  if (std::isnan(physical)) return {lo, EncodeStatus::not_finite};
  const double steps = (physical - signal.offset) / signal.factor;
  const auto lo_d = static_cast<double>(lo);
  const auto hi_d = static_cast<double>(hi);
  // Within half a step of a limit is rounding, not clamping.
  if (steps < lo_d) return {lo, steps < lo_d - 0.5 ? EncodeStatus::clamped : EncodeStatus::ok};
  if (steps > hi_d) return {hi, steps > hi_d + 0.5 ? EncodeStatus::clamped : EncodeStatus::ok};
  return {static_cast<std::int64_t>(std::round(steps)), EncodeStatus::ok};
}

double raw_to_physical(const SignalDescriptor& signal, std::int64_t raw) {
  return static_cast<double>(raw) * signal.factor + signal.offset;
}

bool raw_in_range(const SignalDescriptor& signal, std::int64_t raw) {
  return raw >= signal.raw_min() && raw <= signal.raw_max();
}

}  // namespace derail::can
