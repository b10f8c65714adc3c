#pragma once
// The derailment criteria the monitor evaluates side by side, every tick (docs/criteria.md); the
// value is the criterion's bit in the exceeded set (CAN CA_Exceeded). Each has its own processing
// and limit.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace derail::monitor {

enum class Criterion : std::uint8_t {
  en14363_wheel_dq = 0,     // EN 14363: (Y/Q) 2 m sliding mean per wheel >= 0.8
  en14363_track_shift = 1,  // EN 14363 (Prud'homme): |(Sum Y) 2 m| per axle >= alpha (10 + P0/3) kN
  japanese_duration = 2,    // Japanese practice: Y/Q >= 0.8 sustained for 0.05 s
  fra_wheel_lv = 3,         // FRA: single-wheel L/V >= Nadal (mu 0.5) over 5 ft
  fra_truck_side_lv = 4,    // FRA: truck-side L/V (Sum L / Sum V of one side of a bogie) >= 0.6 over 5 ft
  fra_axle_lateral = 5,     // FRA: net axle lateral force >= 0.5 x static axle load over 5 ft
  fra_wheel_unloading = 6,  // FRA: vertical wheel force <= 10 % of static (unloading >= 0.9) over 5 ft
  weinstock_axle_sum = 7,   // Weinstock: Sum |L/V| of an axle >= Nadal(flanging wheel) + mu, over 5 ft
};
inline constexpr std::size_t kCriterionCount = 8;
inline constexpr std::array<Criterion, kCriterionCount> kCriteria{
    Criterion::en14363_wheel_dq,    Criterion::en14363_track_shift, Criterion::japanese_duration,
    Criterion::fra_wheel_lv,        Criterion::fra_truck_side_lv,   Criterion::fra_axle_lateral,
    Criterion::fra_wheel_unloading, Criterion::weinstock_axle_sum};
constexpr std::uint8_t criterion_bit(Criterion c) { return static_cast<std::uint8_t>(1U << static_cast<unsigned>(c)); }

std::string_view to_string(Criterion criterion);  // "en14363_wheel_dq", as files spell it
std::string_view label(Criterion criterion);      // "EN 14363 Y/Q 2 m", as io/derail.dbc reads
std::optional<Criterion> criterion_from_string(std::string_view name);

}  // namespace derail::monitor
