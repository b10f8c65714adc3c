#pragma once
// An enum's texts as a table indexed by its value (the enums numbered from 0 without gaps, Last
// the last of them); a value past the table reads `beyond`. Freestanding.
#include <array>
#include <cstddef>
#include <string_view>

namespace derail::candump {

template <auto Last, std::size_t N>
constexpr std::string_view enum_text(const std::array<std::string_view, N>& table, decltype(Last) value,
                                     std::string_view beyond) {
  static_assert(N == static_cast<std::size_t>(Last) + 1, "a text for every value");
  const auto i = static_cast<std::size_t>(value);
  return i < N ? table[i] : beyond;
}

}  // namespace derail::candump
