#pragma once
// The monitor's settings as bytes: what a host writes from a monitor configuration (`derail config
// export`, through the host's one configuration reader) and an image without a TOML parser reads
// (the Cortex-M7 image takes it through semihosting, like a map file). Explicit little-endian, so
// the bytes are the same on every target; a content hash recognises a damaged block.
//
// Layout: header (32 bytes)
//   magic "DRLSET\0\0" (8) | format version u32 | reserved u32 = 0 | payload length u64 |
//   content hash u64 (FNV-1a of the payload)
// payload
//   flags u32 (bit 0: prediction ahead on) |
//   vehicle: every field of model::kParamFields in order (f64), the bump stop (free gap f64,
//     points u32, deflections f64 x kMaxPoints, forces f64 x kMaxPoints), creep law u8, contact
//     model u8, wheel and rail profile names (24 bytes each, NUL-padded), contact-table hash u64 |
//   prediction: caution_dq, caution_unloading (f64) |
//   inputs: speed_stale_s, geometry_stale_s, untrusted_after_s (f64) | track: transition_m (f64),
//     the track quality class's name (16 bytes, NUL-padded) |
//   processing: mode u8, window_m, min_duration_s (f64) |
//   alerts: caution_dq, warning_dq, critical_dq (f64), flange_angle_deg and friction (each: set u8,
//     f64), clear_margin, hold_s, unloading_caution, unloading_warning (f64)
// Parsing never throws and never allocates: a status says what is wrong.
#include <cstddef>
#include <cstdint>

#include "derail/monitor/format_status.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::monitor {

// 2: the vehicle's contact model, profile names and contact-table hash follow the creep law.
// 3: the track quality class ([track] quality) follows the transition.
inline constexpr std::uint32_t kSettingsBlockVersion = 3;
inline constexpr std::size_t kSettingsHeaderBytes = 32;

struct SettingsBlock {
  MonitorSettings settings;
  bool prediction = true;  // prediction ahead from a curving map (the built-in one or a map file)
};

// The settings of the built-in configuration: the default vehicle with its default creep law and
// every other setting at its default (what the host resolves from an empty configuration).
SettingsBlock default_settings_block();

// Bytes a block takes (every block has the same size).
std::size_t settings_block_size();
// Writes the block into out[0, capacity); returns the bytes written, 0 if capacity is too small.
std::size_t serialise_settings_block(const SettingsBlock& block, std::uint8_t* out, std::size_t capacity);

struct SettingsParse {
  FormatStatus status = FormatStatus::truncated;
  std::uint64_t content_hash = 0;  // as the header says
  std::uint64_t payload_hash = 0;  // of the payload as read (differs when damaged)
  const char* invalid = "";        // for invalid_value: which value
  bool ok() const { return status == FormatStatus::ok; }
};
// Reads a block. On ok, `block` holds it; otherwise it is left at default_settings_block().
SettingsParse parse_settings_block(const std::uint8_t* bytes, std::size_t size, SettingsBlock& block);

}  // namespace derail::monitor
