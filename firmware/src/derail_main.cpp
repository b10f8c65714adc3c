// derail: the command-line entry point. Each subcommand lives in its own file (commands.hpp).
#include <CLI/CLI.hpp>

#include "derail/firmware/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"derail: real-time derailment monitor and railway vehicle model (31 DOF)"};
  app.require_subcommand(1);
  int exit_status = 0;
#ifndef DERAIL_REPLAY_ONLY  // cross builds: replay only (CMake option DERAIL_REPLAY_ONLY)
  derail::firmware::add_simulate_command(app, exit_status);
  derail::firmware::add_params_command(app, exit_status);
  derail::firmware::add_sweep_command(app, exit_status);
  derail::firmware::add_critical_speed_command(app, exit_status);
  derail::firmware::add_report_command(app, exit_status);
  derail::firmware::add_monitor_command(app, exit_status);
#endif
  derail::firmware::add_replay_command(app, exit_status);
  CLI11_PARSE(app, argc, argv);
  return exit_status;
}
