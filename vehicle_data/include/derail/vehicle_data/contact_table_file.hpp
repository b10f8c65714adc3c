#pragma once
// The contact-geometry table of a vehicle with profile contact: the built-in one of its profiles,
// track and wheel radius, or a table file (derail profile table --out FILE.table). A file is read
// whole (the file checks of io/files), parsed (contact_table.hpp), checked against the vehicle's
// contact settings and table hash and derived into the model's view, which this part keeps for
// the life of the process and hands to whoever builds the vehicle (model::Vehicle's constructor).
#include <string>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/vehicle_params.hpp"

namespace derail::vehicle_data {

inline constexpr const char* kBuiltinContactTable = "builtin";

// "" if the table's profiles and track are the vehicle's (wheel_radius_m the nominal radius), else
// what differs, e.g. "gauge 1437 mm, the vehicle's 1435 mm".
std::string contact_table_mismatch(const model::ContactGeometry& table, const model::VehicleParams& params);

struct ContactTableResolve {
  bool ok = false;
  const model::ContactGeometry* table = nullptr;  // when ok: the built-in table or the file's, kept
  std::string error;                              // the reason, naming the file; the caller adds its own file and key
  const char* key = "";                           // the parameter key the error is about
};

// `table` is kBuiltinContactTable or a path (relative to `relative_to_dir` unless absolute).
ContactTableResolve resolve_contact_table(const std::string& table, const std::string& relative_to_dir,
                                          const model::VehicleParams& params);

}  // namespace derail::vehicle_data
