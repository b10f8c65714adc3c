#pragma once
// Turning the command line's vehicle choice (--vehicle, --set, --creep, --contact) into a parameter
// set, its contact table resolved.
#include <string>
#include <vector>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/vehicle_params.hpp"

namespace derail::vehicle_data {

struct VehicleChoice {
  std::string vehicle = "default";    // default | manchester | FILE.toml
  std::vector<std::string> variants;  // "Kpz=soft", "Csy=hard", ...
  std::string creep = "heuristic";    // linear | heuristic
  std::string contact;                // profile | conical; empty: the vehicle's own (built-in: profile)
};

struct VehicleChoiceResult {
  bool ok = false;
  model::VehicleParams params{};
  // When ok: the set's contact table for the vehicle's constructor (built in or from the set's
  // file, kept for the process); null for a conical set without one.
  const model::ContactGeometry* contact_table = nullptr;
  std::string error;
};

VehicleChoiceResult resolve_vehicle(const VehicleChoice& choice);

}  // namespace derail::vehicle_data
