#include "derail/tools/run_choice.hpp"

#include <fmt/format.h>

namespace derail::tools {

RunChoiceResult resolve_run_choice(const vehicle_data::VehicleChoice& vehicle, const IrregularityChoice& irregularity,
                                   std::string_view command, std::FILE* err) {
  RunChoiceResult r;
  r.vehicle = vehicle_data::resolve_vehicle(vehicle);
  if (!r.vehicle.ok) {
    fmt::print(err, "derail {}: {}\n", command, r.vehicle.error);
    return r;
  }
  r.irregularity = resolve_irregularity(irregularity);
  if (!r.irregularity.ok) {
    fmt::print(err, "derail {}: {}\n", command, r.irregularity.error);
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace derail::tools
