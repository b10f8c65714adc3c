#pragma once
// What a reader of the core's byte formats (the curving map, the settings block) finds wrong with
// a file: one list for both. The framing both share comes first (its header, length and content
// hash), then what each format checks of its own payload; a reader returns only what applies to it.
#include <cstdint>

namespace derail::monitor {

enum class FormatStatus : std::uint8_t {
  ok = 0,
  // The framing.
  truncated,              // shorter than its header or its payload length says
  bad_magic,              // not the format the reader reads
  unsupported_version,    // written by another format version
  bad_header,             // a reserved header word is not 0 (another writer's field: not ours to drop)
  trailing_bytes,         // longer than its payload length says
  content_hash_mismatch,  // the payload is damaged
  // The settings block.
  invalid_value,  // a value no configuration can have (not finite, an unknown code, thresholds out of order,
                  // a vehicle value outside its plausible range, an unset option with a value)
  // The curving map.
  bad_grid,             // the axes are not a usable grid (or larger than the map can hold)
  inputs_mismatch,      // built from other inputs than the configuration's (curving_map_identity.hpp)
  transition_mismatch,  // built for another curve transition than the track follower's
  bad_cell,             // a cell holds a non-finite value or undefined flag bits, or a row's speeds decrease
  bad_quality_class,    // a track quality class is not usable (code, name, source, statistics, duplicate, too many)
};
inline constexpr std::uint8_t kFormatStatusCount = 13;

const char* to_string(FormatStatus s);

}  // namespace derail::monitor
