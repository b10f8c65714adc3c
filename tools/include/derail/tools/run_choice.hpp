#pragma once
// What a run command (simulate, sweep) resolves before it runs: the vehicle and the irregularity.
#include <cstdio>
#include <string_view>

#include "derail/tools/irregularity_choice.hpp"
#include "derail/vehicle_data/vehicle_choice.hpp"

namespace derail::tools {

struct RunChoiceResult {
  bool ok = false;
  vehicle_data::VehicleChoiceResult vehicle;
  IrregularityChoiceResult irregularity;
};

// The vehicle, then the irregularity; the first that fails is printed as "derail COMMAND: reason"
// on `err` and the result is not ok (the command then exits with 2).
RunChoiceResult resolve_run_choice(const vehicle_data::VehicleChoice& vehicle, const IrregularityChoice& irregularity,
                                   std::string_view command, std::FILE* err);

}  // namespace derail::tools
