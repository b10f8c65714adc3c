#pragma once
// Unsigned numbers in decimal without printf, freestanding: the candump line's timestamp and the
// Cortex-M7 console text (firmware/m7, which links this library through its log port) share it.
#include <cstdint>

namespace derail::candump {

// v in decimal, most significant digit first, each through put(c); zero-padded to `width` digits.
template <class Put>
constexpr void put_decimal(std::uint64_t v, int width, Put put) {
  char digits[20];  // 2^64 - 1 has 20 digits
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  for (int i = n; i < width; ++i) put('0');
  while (n > 0) put(digits[--n]);
}

}  // namespace derail::candump
