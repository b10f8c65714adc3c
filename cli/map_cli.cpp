// `derail map build` (and the build's own `derail-map-build`, which takes the same options at its
// top level): option parsing only; the work is in tools/src/map_build_command.cpp.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "derail/cli/cli_checks.hpp"
#include "derail/tools/map_build_command.hpp"

namespace derail::cli {

void add_map_build_options(CLI::App& c, int& exit_status) {
  auto o = std::make_shared<tools::MapBuildOptions>();
  CLI::Option* config = c.add_option("--config", o->config, "Monitor configuration (TOML): its vehicle and transition");
  c.add_option("--vehicle", o->vehicle.vehicle, "default, manchester or FILE.toml")
      ->capture_default_str()
      ->excludes(config);
  c.add_option("--set", o->vehicle.variants, "Variant NAME=soft|hard, NAME one of Kpz Kpy Csz Csy (repeatable)")
      ->excludes(config);
  c.add_option("--creep", o->vehicle.creep, "Creep law: heuristic or linear")->capture_default_str()->excludes(config);
  c.add_option("--contact", o->vehicle.contact,
               "Wheel-rail contact: profile or conical; default the vehicle's (built-in: profile)")
      ->excludes(config);
  c.add_option("--transition-m", o->transition_m, "Curve transition of the track follower, m")
      ->capture_default_str()
      ->check(finite_in(0.0, 2000.0))
      ->excludes(config);
  c.add_option("--grid", o->grid, "standard or reduced (tests)")->capture_default_str();
  c.add_option("--quality", o->quality,
               "Track quality classes besides the steady values: german-low, german-high, NAME=FILE.csv "
               "(measured), or ideal alone for none (repeatable)")
      ->capture_default_str();
  c.add_option("--quality-seed", o->quality_seed, "First seed of the generated classes' tracks")->capture_default_str();
  c.add_option("--quality-seeds", o->quality_seeds, "Generated tracks per class")
      ->capture_default_str()
      ->check(CLI::Range(1u, 64u));
  c.add_option("--threads", o->threads, "Worker threads (0: all cores)")->capture_default_str()->check(thread_count());
  c.add_option("--out", o->out, "The map file to write")->required();
  c.add_flag("--quiet", o->quiet, "No summary line, no progress on standard error (shown only on a terminal)");
  c.callback([o, &exit_status] {
    if (const std::string e = contradicting_variants(o->vehicle.variants); !e.empty())
      return usage_error(exit_status, "map build", e);
    exit_status = tools::run_map_build_command(*o, stdout, stderr);
  });
}

void add_map_command(CLI::App& app, int& exit_status) {
  CLI::App* map = app.add_subcommand("map", "Curving maps for the monitor's prediction ahead");
  map->require_subcommand(1);
  CLI::App* build =
      map->add_subcommand("build", "Build the curving map of a vehicle ahead of time and write it as a map file");
  add_map_build_options(*build, exit_status);
}

}  // namespace derail::cli
