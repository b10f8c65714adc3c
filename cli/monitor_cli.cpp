// `derail monitor`: option parsing only.
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "derail/cli/cli_checks.hpp"
#include "derail/linux_port/monitor_command.hpp"

namespace derail::cli {

using namespace linux_port;  // the options structs and run functions this file parses for

// --seconds: at least one tick (5 ms), at most a year; absent, the monitor runs until stopped.
constexpr double kMinMonitorSeconds = 0.005;
constexpr double kMaxMonitorSeconds = 366.0 * 86400.0;

void add_monitor_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<MonitorOptions>();
  CLI::App* c = app.add_subcommand("monitor", "Run the real-time derailment monitor (200 Hz) on a CAN interface");
  c->add_option("--can", o->can_interface, "SocketCAN interface, e.g. can0 or vcan0");
  c->add_flag("--dds", o->dds, "Also take inputs and publish outputs over DDS");
  c->add_option("--dds-config", o->dds_config, "Cyclone DDS XML configuration (default: loopback only)");
  c->add_option("--dds-naming", o->dds_naming,
                "DDS topic and type names: native (derail_status) or ros2 (rt/derail/status, derail_msgs); default: "
                "the configuration's [interfaces] dds_naming, else native")
      ->check(CLI::IsMember({"native", "ros2"}));
  c->add_option("--config", o->config, "Monitor configuration (TOML)");
  c->add_option("--map", o->map,
                "Curving map file for the prediction (default: the configuration's, or the built-in one)");
  c->add_option("--channel", o->channel,
                "One channel of a two-channel pair: a (the master) or b (the checker); default: the configuration's "
                "[pair] channel, else alone")
      ->check(CLI::IsMember({"a", "b"}));
  c->add_option("--seconds", o->seconds, "Stop by itself after this long, s (absent: run until SIGINT/SIGTERM)")
      ->check(finite_in(kMinMonitorSeconds, kMaxMonitorSeconds));
  c->callback([o, &exit_status] { exit_status = run_monitor_command(*o, stdout, stderr); });
}

}  // namespace derail::cli
