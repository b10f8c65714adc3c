#include "derail/linux_port/config_export_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <string_view>
#include <vector>

#include "derail/files/atomic_file.hpp"
#include "derail/linux_port/monitor_setup.hpp"
#include "derail/monitor/settings_block.hpp"

namespace derail::linux_port {

int run_config_export_command(const ConfigExportOptions& o, std::FILE* out, std::FILE* err) {
  const MonitorSetupResult s = set_up_monitor(o.config, o.map);
  if (!s.ok) {
    fmt::print(err, "derail config export: {}\n", s.error);
    return 2;
  }
  monitor::SettingsBlock block;
  block.settings = s.setup.settings;
  block.prediction = s.setup.config.prediction;
  std::vector<std::uint8_t> bytes(monitor::settings_block_size());
  if (monitor::serialise_settings_block(block, bytes.data(), bytes.size()) != bytes.size()) {
    fmt::print(err, "derail config export: the settings block does not fit its own size\n");
    return 1;
  }
  monitor::SettingsBlock check;
  const monitor::SettingsParse p = monitor::parse_settings_block(bytes.data(), bytes.size(), check);
  if (!p.ok()) {  // a configuration the host accepts but the block cannot carry: a bug, said so
    fmt::print(err, "derail config export: the settings block does not read back: {} {}\n",
               monitor::to_string(p.status), p.invalid);
    return 1;
  }
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (const std::string e = files::write_file_atomically(o.out, text); !e.empty()) {
    fmt::print(err, "derail config export: --out {}\n", e);
    return 1;
  }
  fmt::print(out, "settings_hash={:016x}\n", p.content_hash);
  if (!block.prediction) {
    fmt::print(out, "prediction=off\n");
  } else if (s.setup.config.map.empty()) {
    fmt::print(out, "prediction=built-in\n");
  } else {
    fmt::print(out, "prediction=map\nmap={}\n", std::filesystem::absolute(s.setup.config.map).string());
  }
  return 0;
}

}  // namespace derail::linux_port
