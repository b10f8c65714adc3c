#include "derail/monitor/criterion.hpp"

#include "names.hpp"

namespace derail::monitor {
namespace {

constexpr std::array<std::string_view, kCriterionCount> kNames{
    "en14363_wheel_dq",  "en14363_track_shift", "japanese_duration",   "fra_wheel_lv",
    "fra_truck_side_lv", "fra_axle_lateral",    "fra_wheel_unloading", "weinstock_axle_sum"};
// The value table of the criteria in io/derail.dbc.
constexpr std::array<std::string_view, kCriterionCount> kLabels{
    "EN 14363 Y/Q 2 m",   "EN 14363 track shift", "Y/Q duration",        "FRA wheel L/V",
    "FRA truck side L/V", "FRA net axle L/V",     "FRA wheel unloading", "Weinstock axle sum"};

}  // namespace

std::string_view to_string(Criterion criterion) { return names::of(kNames, criterion); }
std::string_view label(Criterion criterion) { return names::of(kLabels, criterion); }
std::optional<Criterion> criterion_from_string(std::string_view name) { return names::parse<Criterion>(kNames, name); }

}  // namespace derail::monitor
