#pragma once
// The monitor's TOML configuration: thresholds, processing, vehicle, inputs, interfaces and
// real-time options. Every key is optional (defaults below); an unknown key, a wrong type or a
// value out of range fails at start with the file, the key and the reason.
#include <string>
#include <vector>

#include "derail/dds/naming.hpp"
#include "derail/monitor/cross_check.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::linux_port {

struct RealtimeOptions {
  int priority = 0;          // SCHED_FIFO priority, 0: normal scheduling
  int cpu = -1;              // CPU affinity, -1: any
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE)
};

struct MonitorConfig {
  std::string vehicle = "default";    // default | manchester | FILE.toml
  std::vector<std::string> variants;  // "Kpz=hard", ...
  std::string creep = "heuristic";
  std::string contact;  // profile | conical; "" the vehicle's own (built-in: profile)
  monitor::InputLimits inputs;
  monitor::TrackFollowerConfig track;
  // [track] quality: the track quality class assumed until the train's bus names one (a class the
  // curving map holds, checked at set-up; with the prediction off, a well-formed name).
  std::string track_quality = "german-low";
  monitor::DqProcessorConfig processing;
  monitor::AlertThresholds alerts;
  monitor::CriteriaConfig criteria;  // evaluated every tick; `drivers` raise the alert
  bool prediction = true;            // prediction ahead from a curving map built ahead of time
  std::string map;                   // its map file; "" the built-in vehicle's map
  std::string can_interface;         // "" none
  bool dds = false;
  std::string dds_config;                        // "" the built-in loopback configuration
  bool dds_security_required = false;            // dds_security = "required": refuse a domain without DDS Security
  dds::Naming dds_naming = dds::Naming::native;  // dds_naming = "ros2": ROS 2 topic and type names
  RealtimeOptions realtime;
  // [pair]: one channel of a two-channel pair (docs/safety.md): channel "a" (the master) or "b"
  // (the checker), "" alone; the missing-record limit in ticks and the level of the safe state.
  std::string pair_channel;
  monitor::CrossCheckConfig pair;
};

struct MonitorConfigResult {
  bool ok = false;
  MonitorConfig config;
  std::string error;  // "FILE: key 'section.key': reason"
};

MonitorConfigResult load_monitor_config(const std::string& path);
MonitorConfigResult parse_monitor_config(std::string_view toml_text, std::string_view source_name);

// The settings the Monitor object takes (vehicle parameters resolved), or an error.
struct MonitorSettingsResult {
  bool ok = false;
  monitor::MonitorSettings settings;
  std::string error;
};
MonitorSettingsResult resolve_settings(const MonitorConfig& config);

}  // namespace derail::linux_port
