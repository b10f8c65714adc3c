#pragma once
// An enum's identifiers and labels as tables indexed by its value (the enums here number their
// values from 0 without gaps); anything beyond the table reads "invalid".
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace derail::monitor::names {

template <class Enum, std::size_t N>
constexpr std::string_view of(const std::array<std::string_view, N>& table, Enum value) {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? table[i] : std::string_view("invalid");
}

template <class Enum, std::size_t N>
constexpr std::optional<Enum> parse(const std::array<std::string_view, N>& table, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (table[i] == name) return static_cast<Enum>(i);
  return std::nullopt;
}

}  // namespace derail::monitor::names
