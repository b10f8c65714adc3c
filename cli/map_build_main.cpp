// derail-map-build: `derail map build` as a program of its own, for the build, which generates the
// built-in vehicle's map with it before `derail` itself (which contains that map) can be linked.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "derail/cli/cli_checks.hpp"

int main(int argc, char** argv) {
  CLI::App app{"derail-map-build: build a curving map ahead of time (the same as `derail map build`)"};
  int exit_status = 0;
  derail::cli::add_map_build_options(app, exit_status);
  return derail::cli::run_command_line(app, argc, argv, exit_status, "derail-map-build");
}
