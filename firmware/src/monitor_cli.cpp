// `derail monitor` and `derail replay`: option parsing only.
#include <CLI/CLI.hpp>

#include <memory>

#include "derail/firmware/commands.hpp"
#include "derail/firmware/monitor_command.hpp"
#include "derail/firmware/replay_command.hpp"

namespace derail::firmware {

void add_replay_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* c = app.add_subcommand("replay", "Run the monitor in virtual time over a candump log of input frames");
  c->add_option("input", o->input, "Input candump log (any interface name)")->required();
  c->add_option("--out", o->output, "Write every output frame to this candump log (virtual timestamps)");
  c->add_option("--config", o->config, "Monitor configuration (TOML)");
  c->add_option("--timeline-every-s", o->timeline_every_s, "Timeline line interval, s")->capture_default_str();
  c->add_flag("--quiet", o->quiet, "No timeline");
  c->callback([o, &exit_status] { exit_status = run_replay_command(*o, stdout, stderr); });
}

}  // namespace derail::firmware

#ifndef DERAIL_REPLAY_ONLY  // cross builds have no SocketCAN/DDS monitor (CMake option DERAIL_REPLAY_ONLY)
namespace derail::firmware {

void add_monitor_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<MonitorOptions>();
  CLI::App* c = app.add_subcommand("monitor", "Run the real-time derailment monitor (200 Hz) on a CAN interface");
  c->add_option("--can", o->can_interface, "SocketCAN interface, e.g. can0 or vcan0");
  c->add_flag("--dds", o->dds, "Also take inputs and publish outputs over DDS");
  c->add_option("--dds-config", o->dds_config, "Cyclone DDS XML configuration (default: loopback only)");
  c->add_option("--config", o->config, "Monitor configuration (TOML)");
  c->add_option("--seconds", o->seconds, "Stop by itself after this long (0: run until SIGINT/SIGTERM)");
  c->callback([o, &exit_status] { exit_status = run_monitor_command(*o, stdout, stderr); });
}

}  // namespace derail::firmware
#endif
