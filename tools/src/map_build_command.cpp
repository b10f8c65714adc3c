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
#include "derail/tools/progress.hpp"
#include "derail/track/irregularity_csv.hpp"

namespace derail::tools {

namespace {

std::string quality_names(const monitor::CurvingMap& map) {
  std::string s;
  for (std::size_t q = 0; q < map.quality_count(); ++q)
    s += fmt::format("{}{} ({})", q == 0 ? ": " : ", ", map.quality_class(q).name.data(), map.quality_class(q).code);
  return s;
}

}  // namespace

int run_map_build_command(const MapBuildOptions& o, std::FILE* out, std::FILE* err) {
  model::VehicleParams params{};
  const model::ContactGeometry* contact_table = nullptr;  // a loaded table file's (vehicle_data keeps it)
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
    contact_table = s.settings.contact_table;
    transition_m = s.settings.track.transition_m;
    vehicle_name = c.config.vehicle;
  } else {
    const vehicle_data::VehicleChoiceResult v = vehicle_data::resolve_vehicle(o.vehicle);
    if (!v.ok) {
      fmt::print(err, "derail map build: {}\n", v.error);
      return 2;
    }
    params = v.params;
    contact_table = v.contact_table;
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
  std::vector<QualityClassInput> classes;
  monitor::TrackQualityCode next_measured = monitor::kQualityMeasuredFirst;
  for (const std::string& q : o.quality) {
    if (q == "ideal") continue;
    if (const auto spectrum = track::parse_spectrum(q)) {
      classes.push_back(spectrum_quality_class(*spectrum, o.quality_seed, o.quality_seeds));
      continue;
    }
    const std::size_t eq = q.find('=');
    if (eq == std::string::npos) {
      fmt::print(err, "derail map build: --quality '{}': expected ideal, german-low, german-high or NAME=FILE.csv\n",
                 q);
      return 2;
    }
    const std::string name = q.substr(0, eq), file = q.substr(eq + 1);
    const track::IrregularityLoadResult l = track::load_irregularity_csv(file);
    if (!l.ok) {
      fmt::print(err, "derail map build: --quality {}: {}\n", name, l.error);
      return 2;
    }
    if (next_measured > monitor::kQualityMeasuredLast) {
      fmt::print(err, "derail map build: --quality {}: too many measured classes\n", name);
      return 2;
    }
    MeasuredQualityClass m = measured_quality_class(next_measured++, name, l.track);
    if (!m.error.empty()) {
      fmt::print(err, "derail map build: --quality {}: {}\n", q, m.error);
      return 2;
    }
    classes.push_back(std::move(m.input));
  }
  CurvingMapBuild built;
  {
    ProgressReporter progress(err, "derail map build", curving_map_runs(grid, classes.size()),
                              progress_wanted(err, o.quiet));
    built = build_curving_map(params, grid, classes, o.threads, contact_table, [&] { progress.step(); });
  }
  if (!built.ok()) {
    fmt::print(err, "derail map build: {}\n", built.error);
    return 2;
  }
  const std::uint64_t inputs_hash = monitor::curving_map_inputs_hash(params, *built.map, contact_table);
  std::vector<std::uint8_t> bytes(monitor::serialised_size(*built.map));
  if (monitor::serialise_curving_map(*built.map, inputs_hash, bytes.data(), bytes.size()) != bytes.size()) {
    fmt::print(err, "derail map build: the map does not serialise (an internal error)\n");
    return 1;
  }
  const std::string e =
      files::write_file_atomically(o.out, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  if (!e.empty()) {
    fmt::print(err, "derail map build: --out {}\n", e);
    return 1;
  }
  if (!o.quiet) {
    const std::string summary = fmt::format(
        "derail map build: {} ({} cells, {} track quality classes{}, {} bytes) for vehicle {}, {} creep, {} contact, "
        "transition {} m, inputs hash {:016x}, built in {:.1f} s\n",
        o.out, built.map->cell_count(), built.map->quality_count(), quality_names(*built.map), bytes.size(),
        vehicle_name, params.creep_law == model::CreepLaw::linear ? "linear" : "heuristic",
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
