#pragma once
// Turning the command line's vehicle choice (--vehicle, --set, --creep, --contact) into a parameter
// set, its contact table resolved.
#include <string>
#include <vector>

#include "derail/model/vehicle_params.hpp"

namespace derail::vehicle_data {

struct VehicleChoice {
  std::string vehicle = "default";       // default | manchester | FILE.toml
  std::vector<std::string> variants;     // "Kpz=soft", "Csy=hard", ...
  std::string creep = "heuristic";       // linear | heuristic
  std::string contact;                   // profile | conical; empty: the vehicle's own (built-in: profile)
};

struct VehicleChoiceResult {
  bool ok = false;
  model::VehicleParams params{};
  std::string error;
};

VehicleChoiceResult resolve_vehicle(const VehicleChoice& choice);

}  // namespace derail::vehicle_data
