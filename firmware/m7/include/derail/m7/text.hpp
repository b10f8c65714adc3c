#pragma once
// Console text without printf: a fixed buffer that strings and numbers are appended to, cut when
// full. Freestanding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "derail/candump/decimal.hpp"

namespace derail::m7 {

template <std::size_t Capacity>
class Text {
 public:
  Text& operator<<(std::string_view s) {
    for (const char c : s) put(c);
    return *this;
  }
  Text& operator<<(const char* s) { return *this << std::string_view(s); }
  Text& operator<<(std::uint64_t v) {
    candump::put_decimal(v, 1, [this](char c) { put(c); });
    return *this;
  }
  Text& hex(std::uint64_t v) {
    constexpr char kHex[] = "0123456789abcdef";
    for (int d = 15; d >= 0; --d) put(kHex[(v >> (4 * d)) & 0xFu]);
    return *this;
  }
  const char* c_str() const { return text_; }
  std::string_view view() const { return {text_, size_}; }
  void clear() {
    size_ = 0;
    text_[0] = '\0';
  }

 private:
  void put(char c) {
    if (size_ + 1 < Capacity) {
      text_[size_++] = c;
      text_[size_] = '\0';
    }
  }
  char text_[Capacity] = {};
  std::size_t size_ = 0;
};

}  // namespace derail::m7
