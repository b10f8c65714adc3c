#pragma once
// A structure-aware decoder for the binary file harnesses (curving map, settings block, contact
// table): the fuzz bytes either are the file, or are edits applied to a valid file of that format
// (the built-in map, the default settings block, a synthesised contact table), after which the
// length field and the content hash may be made right again, so that the parser's value checks are
// reached instead of stopping at the hash. Input layout:
//   [mode] then, for mode bit 0 clear: the file's bytes as they are;
//   for mode bit 0 set: edits, each [op] [offset lo] [offset hi] [value...]:
//     op % 8 == 0  set one byte                     (1 value byte)
//     op % 8 == 1  set a little-endian u32          (4)
//     op % 8 == 2  set a double from a list of edge values (NaN, inf, -0, huge, tiny, -1...)  (1)
//     op % 8 == 3  set a double from 8 raw bytes    (8)
//     op % 8 == 4  truncate at the offset
//     op % 8 == 5  insert a byte at the offset      (1)
//     op % 8 == 6  flip one bit                     (1: bit index)
//     op % 8 == 7  set a little-endian u64          (8)
//   mode bit 1: make the length field right again; mode bit 2: make the content hash right again
//   (each harness says where its fields are).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace derail::fuzz {

struct Decoded {
  std::vector<std::uint8_t> bytes;
  bool edited = false;
  bool fix_length = false;
  bool fix_hash = false;
};

inline void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4 && at + i < b.size(); ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void put_u64(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8 && at + i < b.size(); ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint64_t get_u64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{p[i]} << (8 * i);
  return v;
}

inline double edge_double(std::uint8_t k) {
  static const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  -0.0,
                                  0.0,
                                  1.0,
                                  -1.0,
                                  std::numeric_limits<double>::max(),
                                  -std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::denorm_min(),
                                  std::numeric_limits<double>::min(),
                                  1e-12,
                                  1e12,
                                  0.5,
                                  2.0,
                                  100.0,
                                  1e300,
                                  -1e-300,
                                  4294967296.0,
                                  0.1};
  return values[k % (sizeof values / sizeof values[0])];
}

// `base`: the valid file edits start from.
inline Decoded decode(const std::uint8_t* data, std::size_t size, const std::vector<std::uint8_t>& base) {
  Decoded d;
  if (size == 0) return d;
  const std::uint8_t mode = data[0];
  ++data;
  --size;
  d.fix_length = (mode & 2) != 0;
  d.fix_hash = (mode & 4) != 0;
  if ((mode & 1) == 0) {
    d.bytes.assign(data, data + size);
    return d;
  }
  d.edited = true;
  d.bytes = base;
  std::size_t i = 0;
  auto take = [&](std::size_t n) -> const std::uint8_t* {
    if (i + n > size) return nullptr;
    const std::uint8_t* p = data + i;
    i += n;
    return p;
  };
  while (const std::uint8_t* h = take(3)) {
    std::vector<std::uint8_t>& b = d.bytes;
    const std::size_t at = b.empty() ? 0 : (std::size_t{h[1]} | (std::size_t{h[2]} << 8)) % (b.size() + 1);
    switch (h[0] % 8) {
      case 0:
        if (const auto* v = take(1); v != nullptr && at < b.size()) b[at] = v[0];
        break;
      case 1:
        if (const auto* v = take(4)) {
          put_u32(b, at, static_cast<std::uint32_t>(v[0] | (v[1] << 8) | (v[2] << 16) | (std::uint32_t{v[3]} << 24)));
        }
        break;
      case 2:
        if (const auto* v = take(1)) {
          const double x = edge_double(v[0]);
          std::uint64_t bits = 0;
          std::memcpy(&bits, &x, sizeof bits);
          put_u64(b, at, bits);
        }
        break;
      case 3:
        if (const auto* v = take(8)) put_u64(b, at, get_u64(v));
        break;
      case 4: b.resize(std::min(at, b.size())); break;
      case 5:
        if (const auto* v = take(1)) b.insert(b.begin() + static_cast<std::ptrdiff_t>(std::min(at, b.size())), v[0]);
        break;
      case 6:
        if (const auto* v = take(1); v != nullptr && at < b.size())
          b[at] = static_cast<std::uint8_t>(b[at] ^ (1U << (v[0] & 7)));
        break;
      default:
        if (const auto* v = take(8)) put_u64(b, at, get_u64(v));
        break;
    }
  }
  return d;
}

}  // namespace derail::fuzz
