#pragma once
// The curving map as bytes: the map file that `derail map build` writes and the monitor reads, and
// the built-in vehicle's map compiled into the image (the same bytes). Explicit little-endian, so
// the bytes are the same on every target.
//
// Layout: header (40 bytes)
//   magic "DRLMAP\0\0" (8) | format version u32 | reserved u32 = 0 | payload length u64 |
//   inputs hash u64 (curving_map_identity.hpp: what the map was built from) |
//   content hash u64 (FNV-1a of the payload: a damaged file is recognised)
// payload
//   curvature nodes: count u32, then f64 each | acceleration nodes: count u32, then f64 each |
//   the grid's settings, f64 each, in the order of kCurvingMapGridSettings |
//   track quality classes: count u32 (at most CurvingMap::kMaxQualityClasses), then each: code u8,
//   name 16 bytes (NUL-padded), source u8, first seed u64, seeds u32, sections per run u32, source
//   hash u64, its statistics f64 each in the order of kQualityStatisticsSettings |
//   steady cells row by row: dq_max, unloading_max, speed_mps, cant_rad, run_s (f64 each), flags u8
//   (bit 0 wheel_lift, 1 reset, 2 outside_envelope, 3 steady) |
//   per class, in the order above, its cells row by row: dq_max, unloading_max (f64 each), flags u8
//   (bit 0 wheel_lift, 1 reset, 2 outside_envelope)
// Parsing never throws and never allocates: a status says what is wrong.
#include <cstddef>
#include <cstdint>

#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/format_status.hpp"

namespace derail::monitor {

// 2: track quality classes and their estimated maxima.
inline constexpr std::uint32_t kCurvingMapFormatVersion = 2;

struct MapHeader {
  std::uint32_t version = 0;
  std::uint64_t payload_length = 0;
  std::uint64_t inputs_hash = 0;
  std::uint64_t content_hash = 0;  // as the header says
  std::uint64_t payload_hash = 0;  // FNV-1a of the payload as read: differs from content_hash when damaged
};

inline constexpr std::size_t kMapHeaderBytes = 40;

// Bytes the map takes.
std::size_t serialised_size(const CurvingMap& map);
// Writes the map with its inputs hash into out[0, capacity); returns the bytes written, 0 if
// capacity is too small.
std::size_t serialise_curving_map(const CurvingMap& map, std::uint64_t inputs_hash, std::uint8_t* out,
                                  std::size_t capacity);
// Reads a map. On ok, `map` holds it and `header` its header; otherwise `map` is left empty.
FormatStatus parse_curving_map(const std::uint8_t* bytes, std::size_t size, CurvingMap& map, MapHeader& header);

}  // namespace derail::monitor
