#include "derail/tools/map_build_command.hpp"

#include <fmt/format.h>

#include <string_view>
#include <vector>

#include "derail/files/atomic_file.hpp"
#include "derail/files/output_file.hpp"
#include "derail/linux_port/monitor_config.hpp"
#include "derail/monitor/curving_map_format.hpp"
#include "derail/monitor/curving_map_identity.hpp"
#include "derail/tools/curving_map_builder.hpp"

namespace derail::tools {

int run_map_build_command(const MapBuildOptions& o, std::FILE* out, std::FILE* err) {
  model::VehicleParams params{};
  double transition_m = o.transition_m;
  std::string vehicle_name = o.vehicle.vehicle;
  if (!o.config.empty()) {
    const linux_port::MonitorConfigResult c = linux_port::load_monitor_config(o.config);
    if (!c.ok) {
      fmt::print(err, "derail map build: {}\n", c.error);
      return 2;
    }
    const linux_port::MonitorSettingsResult s = linux_port::resolve_settings(c.config);
    if (!s.ok) {
      fmt::print(err, "derail map build: {}: {}\n", o.config, s.error);
      return 2;
    }
    params = s.settings.vehicle;
    transition_m = s.settings.track.transition_m;
    vehicle_name = c.config.vehicle;
  } else {
    const vehicle_data::VehicleChoiceResult v = vehicle_data::resolve_vehicle(o.vehicle);
    if (!v.ok) {
      fmt::print(err, "derail map build: {}\n", v.error);
      return 2;
    }
    params = v.params;
  }
  monitor::CurvingMapGrid grid;
  if (o.grid == "standard") {
    grid = monitor::CurvingMapGrid::standard();
  } else if (o.grid == "reduced") {
    grid = monitor::CurvingMapGrid::reduced();
  } else {
    fmt::print(err, "derail map build: --grid '{}': expected standard or reduced\n", o.grid);
    return 2;
  }
  if (!(transition_m >= 0.0 && transition_m <= 2000.0)) {
    fmt::print(err, "derail map build: --transition-m {}: expected 0 ... 2000 m\n", transition_m);
    return 2;
  }
  grid.transition_m = transition_m;
  const CurvingMapBuild built = build_curving_map(params, grid, o.threads);
  if (!built.ok()) {
    fmt::print(err, "derail map build: {}\n", built.error);
    return 2;
  }
  const std::uint64_t inputs_hash = monitor::curving_map_inputs_hash(params, grid);
  std::vector<std::uint8_t> bytes(monitor::serialised_size(*built.map));
  if (monitor::serialise_curving_map(*built.map, inputs_hash, bytes.data(), bytes.size()) != bytes.size()) {
    fmt::print(err, "derail map build: the map does not serialise (an internal error)\n");
    return 1;
  }
  const std::string e = files::write_file_atomically(
      o.out, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  if (!e.empty()) {
    fmt::print(err, "derail map build: --out {}\n", e);
    return 1;
  }
  if (!o.quiet) {
    const std::string summary = fmt::format(
        "derail map build: {} ({} cells, {} bytes) for vehicle {}, {} creep, {} contact, transition {} m, "
        "inputs hash {:016x}, built in {:.1f} s\n",
        o.out, built.map->cell_count(), bytes.size(), vehicle_name,
        params.creep_law == model::CreepLaw::linear ? "linear" : "heuristic",
        params.contact_model == model::ContactModel::conical ? "conical" : "profile", transition_m, inputs_hash,
        built.build_time_s);
    if (const std::string e2 = files::write_output("-", summary, out); !e2.empty()) {
      fmt::print(err, "derail map build: {}\n", e2);
      return 1;
    }
  }
  return 0;
}

}  // namespace derail::tools
