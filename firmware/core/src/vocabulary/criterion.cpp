#include "derail/monitor/criterion.hpp"

namespace derail::monitor {

std::string_view to_string(Criterion criterion) {
  switch (criterion) {
    case Criterion::en14363_wheel_dq: return "en14363_wheel_dq";
    case Criterion::en14363_track_shift: return "en14363_track_shift";
    case Criterion::japanese_duration: return "japanese_duration";
    case Criterion::fra_wheel_lv: return "fra_wheel_lv";
    case Criterion::fra_truck_side_lv: return "fra_truck_side_lv";
    case Criterion::fra_axle_lateral: return "fra_axle_lateral";
    case Criterion::fra_wheel_unloading: return "fra_wheel_unloading";
    case Criterion::weinstock_axle_sum: return "weinstock_axle_sum";
  }
  return "invalid";
}

std::string_view label(Criterion criterion) {
  switch (criterion) {
    case Criterion::en14363_wheel_dq: return "EN 14363 Y/Q 2 m";
    case Criterion::en14363_track_shift: return "EN 14363 track shift";
    case Criterion::japanese_duration: return "Y/Q duration";
    case Criterion::fra_wheel_lv: return "FRA wheel L/V";
    case Criterion::fra_truck_side_lv: return "FRA truck side L/V";
    case Criterion::fra_axle_lateral: return "FRA net axle L/V";
    case Criterion::fra_wheel_unloading: return "FRA wheel unloading";
    case Criterion::weinstock_axle_sum: return "Weinstock axle sum";
  }
  return "invalid";
}

std::optional<Criterion> criterion_from_string(std::string_view name) {
  for (const Criterion x : kCriteria)
    if (to_string(x) == name) return x;
  return std::nullopt;
}

}  // namespace derail::monitor
