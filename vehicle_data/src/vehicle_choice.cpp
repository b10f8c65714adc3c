#include "derail/vehicle_data/vehicle_choice.hpp"

#include <fmt/format.h>

#include "derail/model/builtin_contact_lookup.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/vehicle_data/vehicle_params_toml.hpp"

namespace derail::vehicle_data {

VehicleChoiceResult resolve_vehicle(const VehicleChoice& choice) {
  VehicleChoiceResult r;
  const model::ContactGeometry* file_table = nullptr;  // the table a parameter file named
  if (choice.vehicle == "default") {
    r.params = model::default_high_speed_vehicle();
  } else if (choice.vehicle == "manchester") {
    r.params = model::manchester_benchmark_vehicle();
  } else {
    const ParamsLoadResult loaded = load_vehicle_params_file(choice.vehicle);
    if (!loaded.ok) {
      r.error = loaded.error;
      return r;
    }
    r.params = loaded.params;
    file_table = loaded.contact_table;
  }
  for (const std::string& v : choice.variants) {
    const auto eq = v.find('=');
    const std::string name = v.substr(0, eq);
    const std::string level = eq == std::string::npos ? "" : v.substr(eq + 1);
    const auto p = model::parse_varied_parameter(name);
    const auto s = model::parse_stiffness(level);
    if (!p || !s) {
      r.error = fmt::format("--set '{}': expected NAME=soft|hard with NAME one of Kpz, Kpy, Csz, Csy", v);
      return r;
    }
    model::apply_variant(r.params, *p, *s);
  }
  if (choice.creep == "linear")
    r.params.creep_law = model::CreepLaw::linear;
  else if (choice.creep == "heuristic")
    r.params.creep_law = model::CreepLaw::heuristic;
  else {
    r.error = fmt::format("--creep '{}': expected linear or heuristic", choice.creep);
    return r;
  }
  if (choice.contact == "profile")
    r.params.contact_model = model::ContactModel::profile;
  else if (choice.contact == "conical")
    r.params.contact_model = model::ContactModel::conical;
  else if (!choice.contact.empty()) {
    r.error = fmt::format("--contact '{}': expected profile or conical", choice.contact);
    return r;
  }
  // Built-in sets, files and variants alike: every value in its plausible range.
  if (const std::string why = implausible_param_message(r.params); !why.empty()) {
    r.error = fmt::format("{}: {}", choice.vehicle, why);
    return r;
  }
  // Variants leave the table hash as it is: the file's table still applies.
  r.contact_table =
      file_table != nullptr ? file_table : model::find_builtin_contact_geometry(r.params.contact_table_hash);
  if (r.params.contact_model == model::ContactModel::profile && r.contact_table == nullptr) {
    r.error = fmt::format("{}: profile contact, but no contact table with hash {:016x} is built in or loaded",
                          choice.vehicle, r.params.contact_table_hash);
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace derail::vehicle_data
