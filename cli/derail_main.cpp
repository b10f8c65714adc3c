// derail: the command-line entry point. Each subcommand lives in its own file (commands.hpp).
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "derail/cli/cli_checks.hpp"

int main(int argc, char** argv) {
  CLI::App app{"derail: real-time derailment monitor and railway vehicle model (31 DOF)"};
  app.require_subcommand(1);
  int exit_status = 0;
#ifdef DERAIL_OFFLINE_TOOLS  // the offline tools' subcommands (CMake option DERAIL_OFFLINE_TOOLS)
  derail::cli::add_simulate_command(app, exit_status);
  derail::cli::add_params_command(app, exit_status);
  derail::cli::add_sweep_command(app, exit_status);
  derail::cli::add_critical_speed_command(app, exit_status);
  derail::cli::add_report_command(app, exit_status);
#endif
#ifndef DERAIL_REPLAY_ONLY  // cross builds: no SocketCAN or DDS (CMake option DERAIL_REPLAY_ONLY)
  derail::cli::add_monitor_command(app, exit_status);
#endif
#ifdef DERAIL_OFFLINE_TOOLS
  derail::cli::add_profile_command(app, exit_status);
#endif
  derail::cli::add_map_command(app, exit_status);
  derail::cli::add_replay_command(app, exit_status);
  derail::cli::add_config_command(app, exit_status);
  // CLI errors exit 2, a failed write to standard output 1 (README, conventions).
  return derail::cli::run_command_line(app, argc, argv, exit_status, "derail");
}
