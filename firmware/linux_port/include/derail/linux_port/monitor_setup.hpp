#pragma once
// From the command line to a monitor ready to tick, the same for `derail monitor` and `derail
// replay`: the configuration file (or the defaults), the settings it resolves to (vehicle,
// thresholds, processing), and the curving map for the prediction ahead — the built-in vehicle's
// (compiled in) or a map file, checked against the configuration before it is used.
#include <cstdint>
#include <memory>
#include <string>

#include "derail/linux_port/monitor_config.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::linux_port {

struct MonitorSetup {
  MonitorConfig config;
  monitor::MonitorSettings settings;
  std::unique_ptr<monitor::CurvingMap> map;  // null: prediction off
  std::string map_source;                    // "built-in" or the map file's path
  std::uint64_t map_inputs_hash = 0;
};

struct MonitorSetupResult {
  bool ok = false;
  MonitorSetup setup;
  std::string error;  // names the file, the key, or both hashes of a map that does not fit
};

// config_path "" = the defaults; map_path overrides the configuration's [prediction] map.
MonitorSetupResult set_up_monitor(const std::string& config_path, const std::string& map_path);

// Reads and checks a curving map for these settings: the built-in one when path is "", else the
// file. On failure the error names the map, what is wrong, and both inputs hashes when they differ.
struct MapLoadResult {
  std::unique_ptr<monitor::CurvingMap> map;
  std::uint64_t inputs_hash = 0;
  std::string error;
};
MapLoadResult load_curving_map(const std::string& path, const monitor::MonitorSettings& settings);

// The classes a map holds, by name ("ideal, german-low, german-high").
std::string held_quality_classes(const monitor::CurvingMap& map);
// "" when the map holds the configured [track] quality; else the error, naming the configuration
// (config_path, "" the defaults), the key, the class, the map (map_source: "built-in" or its path)
// and the classes it holds.
std::string check_track_quality(const std::string& config_path, const std::string& quality,
                                const monitor::CurvingMap& map, const std::string& map_source);

}  // namespace derail::linux_port
