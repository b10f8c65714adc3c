#pragma once
// The tick's status flags (CAN DS_Flags, the DDS status sample's flags carry them bit for bit).
#include <cstdint>

namespace derail::monitor::status_flag {

inline constexpr std::uint16_t speed_input_stale = 1U << 0;
inline constexpr std::uint16_t track_input_stale = 1U << 1;
inline constexpr std::uint16_t frames_rejected_last_second = 1U << 2;
inline constexpr std::uint16_t model_reset = 1U << 3;
inline constexpr std::uint16_t wheel_lift = 1U << 4;
inline constexpr std::uint16_t flange_contact = 1U << 5;
inline constexpr std::uint16_t can_error_passive_or_bus_off = 1U << 6;
inline constexpr std::uint16_t dds_input_lost = 1U << 7;
inline constexpr std::uint16_t tick_overrun = 1U << 8;
// The track quality class in force is not held by the curving map: an input error.
inline constexpr std::uint16_t track_quality_not_held = 1U << 9;
inline constexpr std::uint16_t all = 0x3FF;

}  // namespace derail::monitor::status_flag
