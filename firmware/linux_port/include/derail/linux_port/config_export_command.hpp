#pragma once
// `derail config export [--config FILE] [--map MAP] --out SETTINGS`: a monitor configuration as
// the settings block an image without a TOML parser takes (settings_block.hpp; the Cortex-M7
// image through semihosting). The configuration is read, resolved and checked exactly as `derail
// replay` does it (set_up_monitor: the one configuration reader, the vehicle, and the curving map
// against the vehicle and the transition), so a configuration `derail replay` refuses is refused
// here with the same message and status (2). Prints what the image needs besides the block:
//   settings_hash=<16 hex digits>   the block's content hash
//   prediction=off|built-in|map     and, for a map file, map=<absolute path>
#include <cstdio>
#include <string>

namespace derail::linux_port {

struct ConfigExportOptions {
  std::string config;  // "" the defaults
  std::string map;     // "" the configuration's (or the built-in) curving map
  std::string out;
};

int run_config_export_command(const ConfigExportOptions& o, std::FILE* out, std::FILE* err);

}  // namespace derail::linux_port
