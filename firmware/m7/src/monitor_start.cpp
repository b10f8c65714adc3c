#include "derail/m7/monitor_start.hpp"

#include <new>

#include "derail/m7/image_core.hpp"
#include "derail/monitor/builtin_curving_map.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/curving_map_identity.hpp"

namespace derail::m7 {
namespace {

// Static storage for the parsed map: no heap, the linker counts it in RAM (zeroed storage
// constructed at start-up: as an initialised object it would also take its size in flash, for
// .data). The monitor's storage is the image's core file's (construct_core).
alignas(monitor::CurvingMap) unsigned char map_storage[sizeof(monitor::CurvingMap)];

}  // namespace

void start_monitor(const std::uint8_t* settings, std::size_t settings_size, const char* settings_name,
                   const std::uint8_t* map, std::size_t map_size, const char* map_name, MonitorStart& out,
                   ImageCore core) {
  out.block = monitor::default_settings_block();
  if (settings != nullptr) {
    const monitor::SettingsParse p = monitor::parse_settings_block(settings, settings_size, out.block);
    if (!p.ok()) {
      out.fault = monitor::MonitorFault::configuration_rejected;
      out.message << "configuration rejected: settings " << settings_name << ": " << monitor::to_string(p.status);
      if (p.status == monitor::FormatStatus::content_hash_mismatch) {
        out.message << ": its header says content hash ";
        out.message.hex(p.content_hash) << ", its payload hashes to ";
        out.message.hex(p.payload_hash);
      }
      if (p.status == monitor::FormatStatus::invalid_value) out.message << ": " << p.invalid;
      return;
    }
    out.settings_hash = p.content_hash;
  }
  const monitor::MonitorSettings& s = out.block.settings;
  const monitor::CurvingMap* prediction_map = nullptr;
  if (out.block.prediction) {
    monitor::CurvingMap& curving_map = *new (map_storage) monitor::CurvingMap();
    const bool builtin = map == nullptr;
    const monitor::MapAcceptance a = monitor::accept_curving_map(
        builtin ? monitor::builtin::kCurvingMap : map, builtin ? monitor::builtin::kCurvingMap_size : map_size,
        s.vehicle, s.track.transition_m, curving_map);
    if (!a.ok()) {
      out.fault = monitor::MonitorFault::curving_map_rejected;
      out.message << "curving map rejected: ";
      if (builtin)
        out.message << "the built-in curving map";
      else
        out.message << "map " << map_name;
      out.message << ": " << monitor::to_string(a.status);
      if (a.status == monitor::FormatStatus::content_hash_mismatch) {
        out.message << ": its header says content hash ";
        out.message.hex(a.content_hash) << ", its payload hashes to ";
        out.message.hex(a.payload_hash);
      } else if (a.status == monitor::FormatStatus::inputs_mismatch) {
        out.message << ": it was built from inputs with hash ";
        out.message.hex(a.map_inputs_hash) << ", this configuration's vehicle, creep law and model give ";
        out.message.hex(a.expected_inputs_hash);
      }
      return;
    }
    // The configured track quality class must be one the map holds (as the host's set-up checks).
    if (curving_map.find_quality(s.track_quality.data()) < 0) {
      out.fault = monitor::MonitorFault::configuration_rejected;
      out.message << "configuration rejected: [track] quality '" << s.track_quality.data() << "' is not a class ";
      if (builtin)
        out.message << "the built-in curving map";
      else
        out.message << "map " << map_name;
      out.message << " holds (it holds ideal";
      for (std::size_t q = 0; q < curving_map.quality_count(); ++q)
        out.message << ", " << curving_map.quality_class(q).name.data();
      out.message << ")";
      return;
    }
    out.map_inputs_hash = a.map_inputs_hash;
    prediction_map = &curving_map;
  }
  construct_core(core, s, prediction_map, out);
  if (out.core == nullptr) return;
  out.message << "monitor started: settings ";
  if (settings == nullptr)
    out.message << "built-in";
  else
    out.message.hex(out.settings_hash);
  out.message << ", prediction ";
  if (prediction_map == nullptr)
    out.message << "off";
  else if (map == nullptr)
    out.message << "on (built-in map)";
  else
    out.message << "on (map " << map_name << ")";
  if (core == ImageCore::master) out.message << ", channel a (master) of a pair";
  if (core == ImageCore::checker) out.message << ", channel b (checker) of a pair";
}

}  // namespace derail::m7
