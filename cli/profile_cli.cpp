// `derail profile table|conicity|contact`: the options are tools/profiles' own (profile_cli.cpp there,
// one definition); this file only hangs them under `profile`.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "derail/profiles/profile_cli.hpp"

namespace derail::cli {

void add_profile_command(CLI::App& app, int& exit_status) {
  CLI::App* c = app.add_subcommand(
      "profile", "Wheel-rail contact geometry from wheel and rail profiles: table, conicity, contact");
  c->require_subcommand(1);
  profiles::add_profile_commands(*c, exit_status);
}

}  // namespace derail::cli
