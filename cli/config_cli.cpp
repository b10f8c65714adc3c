// `derail config export`: option parsing only; the work is in firmware/linux_port.
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "derail/linux_port/config_export_command.hpp"

namespace derail::cli {

void add_config_command(CLI::App& app, int& exit_status) {
  CLI::App* config = app.add_subcommand("config", "Monitor configurations for images without a TOML reader");
  config->require_subcommand(1);
  auto o = std::make_shared<linux_port::ConfigExportOptions>();
  CLI::App* c = config->add_subcommand(
      "export",
      "Check a monitor configuration as `derail replay` does and write the settings block the Cortex-M7 image takes");
  c->add_option("--config", o->config, "Monitor configuration (TOML); default: the built-in configuration");
  c->add_option("--map", o->map,
                "Curving map file for the prediction (default: the configuration's, or the built-in one)");
  c->add_option("--out", o->out, "The settings block to write")->required();
  c->callback([o, &exit_status] { exit_status = linux_port::run_config_export_command(*o, stdout, stderr); });
}

}  // namespace derail::cli
