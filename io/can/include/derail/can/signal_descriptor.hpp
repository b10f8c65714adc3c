#pragma once
// Descriptors of signals and messages: the C++ side of io/derail.dbc. The codec reads nothing
// else, and tests/can/dbc_consistency_test compares these descriptors with the DBC file.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace derail::can {

// What a signal is for: E2E fields are filled by the codec, data fields come from the message.
enum class SignalRole : std::uint8_t { data, e2e_crc, e2e_counter };

// One DBC signal, Intel byte order (`@1`). Physical = raw * factor + offset.
struct SignalDescriptor {
  std::string_view name;
  std::uint8_t start_bit = 0;  // LSB position, DBC bit numbering (byte * 8 + bit)
  std::uint8_t length = 0;     // bits, 1..64
  bool is_signed = false;      // two's complement
  double factor = 1.0;
  double offset = 0.0;
  double min = 0.0;  // physical range, as in the DBC [min|max]
  double max = 0.0;
  std::string_view unit;
  SignalRole role = SignalRole::data;

  // Raw bounds of the physical range (ranges are whole multiples of the factor).
  constexpr std::int64_t raw_min() const { return round_to_int((min - offset) / factor); }
  constexpr std::int64_t raw_max() const { return round_to_int((max - offset) / factor); }
  // Bounds of what the bit field can hold (physical signals are at most 32 bits, see
  // frame_set.hpp, so these never overflow).
  constexpr std::int64_t field_min() const { return is_signed ? -(std::int64_t{1} << (length - 1)) : 0; }
  constexpr std::int64_t field_max() const {
    return is_signed ? (std::int64_t{1} << (length - 1)) - 1 : (std::int64_t{1} << length) - 1;
  }

 private:
  // Half away from zero; std::round is not constexpr in C++20.
  static constexpr std::int64_t round_to_int(double x) {
    // x + 0.5 differs from std::lround only just below a half: kept, so that every encoded frame
    // keeps its bits (and std::lround is not constexpr).
    // NOLINTNEXTLINE(bugprone-incorrect-roundings): kept for the bits, see above
    return x >= 0 ? static_cast<std::int64_t>(x + 0.5) : -static_cast<std::int64_t>(-x + 0.5);
  }
};

// One DBC message (BO_) with its E2E Data ID (DBC attribute E2EDataId).
struct MessageDescriptor {
  std::uint32_t id = 0;
  std::string_view name;
  std::uint8_t dlc = 8;
  std::uint8_t e2e_data_id = 0;
  std::string_view sender;
  std::span<const SignalDescriptor> signals;
};

// The largest signal count of any message: fixed-size buffers of physical values use it.
inline constexpr std::size_t kMaxSignalsPerMessage = 9;

}  // namespace derail::can
