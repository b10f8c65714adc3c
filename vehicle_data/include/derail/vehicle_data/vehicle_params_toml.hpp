#pragma once
// Vehicle parameter sets as TOML files: every field of VehicleParams is one key, all required, and
// `contact_table` names the contact table ("builtin" or a table file, relative to the parameter
// file; contact_table_file.hpp), which is resolved while reading. Errors name the file, the key
// and the reason; nothing is returned half-filled.
#include <string>
#include <string_view>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/vehicle_params.hpp"

namespace derail::vehicle_data {

struct ParamsLoadResult {
  bool ok = false;
  model::VehicleParams params{};
  // When ok: the set's contact table (built in, or the file's, kept for the process), for the
  // vehicle's constructor.
  const model::ContactGeometry* contact_table = nullptr;
  std::string error;  // "FILE: key 'K': reason" or "FILE: K = V: outside the plausible range [MIN, MAX] UNIT (source)"
};

// "" if every value of the set lies in its plausible range (model::kParamFields, the one table of
// bounds), else "K = V: outside the plausible range [MIN, MAX] UNIT (source)" for the first that
// does not.
std::string implausible_param_message(const model::VehicleParams& params);

ParamsLoadResult load_vehicle_params_file(const std::string& path);
ParamsLoadResult parse_vehicle_params(std::string_view toml_text, std::string_view source_name);

// The set as a TOML document that parse_vehicle_params reads back to the same bits; `contact_table`
// is what its key says: "builtin" or the table file.
std::string vehicle_params_to_toml(const model::VehicleParams& params, std::string_view title,
                                   std::string_view contact_table = "builtin");

}  // namespace derail::vehicle_data
