#include "derail/linux_port/monitor_setup.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "derail/monitor/builtin_curving_map.hpp"
#include "derail/monitor/curving_map_identity.hpp"

namespace derail::linux_port {

namespace {

std::string hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

// What to do about a map that does not fit, for the error message.
std::string remedy(const std::string& what) {
  return fmt::format(
      "build a map for this configuration with `derail map build --config CONFIG --out MAP` and set "
      "[prediction] map = \"MAP\" (or --map MAP), or set [prediction] enabled = false ({})",
      what);
}

}  // namespace

std::string held_quality_classes(const monitor::CurvingMap& map) {
  std::string s = "ideal";
  for (std::size_t q = 0; q < map.quality_count(); ++q) s += fmt::format(", {}", map.quality_class(q).name.data());
  return s;
}

std::string check_track_quality(const std::string& config_path, const std::string& quality,
                                const monitor::CurvingMap& map, const std::string& map_source) {
  if (map.find_quality(quality.c_str()) >= 0) return "";
  const std::string map_name = map_source == "built-in" ? std::string("the built-in curving map") : "map " + map_source;
  const bool builtin = monitor::builtin_quality_code(quality.c_str()) >= 0;
  return fmt::format(
      "{}: key 'track.quality': '{}' is not a track quality class {} holds (it holds {}): name one of "
      "those, or build a map with it (`derail map build --config CONFIG --quality {}{} --out MAP`)",
      config_path.empty() ? std::string("the default configuration") : config_path, quality, map_name,
      held_quality_classes(map), quality, builtin ? "" : "=FILE.csv");
}

MapLoadResult load_curving_map(const std::string& path, const monitor::MonitorSettings& settings) {
  MapLoadResult r;
  std::vector<std::uint8_t> file;
  const std::uint8_t* bytes = monitor::builtin::kCurvingMap;
  std::size_t size = monitor::builtin::kCurvingMap_size;
  const std::string name = path.empty() ? std::string("the built-in curving map") : "map " + path;
  if (!path.empty()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      r.error = fmt::format("map {}: cannot be read", path);
      return r;
    }
    file.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    bytes = file.data();
    size = file.size();
  }
  auto map = std::make_unique<monitor::CurvingMap>();
  const monitor::MapAcceptance a = monitor::accept_curving_map(
      bytes, size, settings.vehicle, settings.track.transition_m, *map, settings.contact_table);
  switch (a.status) {
    case monitor::FormatStatus::ok:
      r.map = std::move(map);
      r.inputs_hash = a.map_inputs_hash;
      return r;
    case monitor::FormatStatus::inputs_mismatch:
      r.error = fmt::format(
          "{} was built from inputs with hash {}, this configuration's vehicle, creep law and model "
          "give {}: {}",
          name, hex(a.map_inputs_hash), hex(a.expected_inputs_hash),
          remedy(path.empty() ? "the built-in map is for the default vehicle" : "or use its own"));
      return r;
    case monitor::FormatStatus::transition_mismatch:
      r.error = fmt::format(
          "{} was built for a {} m curve transition, the configuration's [track] transition_m is {} "
          "m: {}",
          name, a.map_transition_m, settings.track.transition_m,
          remedy("the map enters curves as the track follower does"));
      return r;
    case monitor::FormatStatus::content_hash_mismatch:
      r.error = fmt::format("{}: {}: its header says content hash {}, its payload hashes to {}", name,
                            monitor::to_string(a.status), hex(a.content_hash), hex(a.payload_hash));
      return r;
    default: r.error = fmt::format("{}: {}", name, monitor::to_string(a.status)); return r;
  }
}

MonitorSetupResult set_up_monitor(const std::string& config_path, const std::string& map_path) {
  MonitorSetupResult r{};  // {}: VehicleParams has no member initializers
  if (!config_path.empty()) {
    MonitorConfigResult c = load_monitor_config(config_path);
    if (!c.ok) {
      r.error = c.error;
      return r;
    }
    r.setup.config = std::move(c.config);
  }
  if (!map_path.empty()) r.setup.config.map = map_path;
  MonitorSettingsResult s = resolve_settings(r.setup.config);
  if (!s.ok) {
    r.error = s.error;
    return r;
  }
  r.setup.settings = s.settings;
  if (r.setup.config.prediction) {
    MapLoadResult m = load_curving_map(r.setup.config.map, r.setup.settings);
    if (!m.map) {
      r.error = m.error;
      return r;
    }
    r.setup.map = std::move(m.map);
    r.setup.map_inputs_hash = m.inputs_hash;
    r.setup.map_source = r.setup.config.map.empty() ? std::string("built-in") : r.setup.config.map;
    // The configured class must be one the map holds: the prediction would otherwise look up
    // values nobody computed for it.
    if (const std::string e =
            check_track_quality(config_path, r.setup.config.track_quality, *r.setup.map, r.setup.map_source);
        !e.empty()) {
      r.error = e;
      return r;
    }
  }
  r.ok = true;
  return r;
}

}  // namespace derail::linux_port
