// `derail simulate` and `derail params`: option parsing only; the work is in simulate_command.cpp.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <memory>

#include "commands.hpp"
#include "derail/cli/cli_checks.hpp"
#include "derail/files/output_file.hpp"
#include "derail/tools/simulate_command.hpp"
#include "derail/vehicle_data/vehicle_params_toml.hpp"

namespace derail::cli {

using namespace tools;  // the options structs and run functions this file parses for

void add_simulate_command(CLI::App& app, int& exit_status) {
  auto sim = std::make_shared<SimulateOptions>();
  auto radius = std::make_shared<double>(0.0);
  CLI::App* c = app.add_subcommand("simulate", "Run the 31-DOF model on a steady curve or straight track");
  c->add_option("--speed-kmh", sim->speed_kmh, "Vehicle speed in km/h")->required();
  CLI::Option* radius_opt =
      c->add_option("--radius-m", *radius, "Curve radius in m: > 0 left-hand, < 0 right-hand; omit for straight track");
  c->add_option("--cant-mm", sim->cant_mm, "Cant (outer rail raised) in mm")->capture_default_str();
  c->add_option("--seconds", sim->seconds, "Simulated time in s (a tick, 0.005 s, ... an hour)")
      ->capture_default_str()
      ->check(finite_in(0.005, 3600.0));
  c->add_option("--creep", sim->vehicle.creep, "Creep law: heuristic or linear")->capture_default_str();
  c->add_option("--contact", sim->vehicle.contact,
                "Wheel-rail contact: profile (the vehicle's wheel and rail profiles) or conical; default the vehicle's "
                "(the built-in ones: profile)");
  c->add_option("--vehicle", sim->vehicle.vehicle, "default, manchester, or a parameter file FILE.toml")
      ->capture_default_str();
  c->add_option("--set", sim->vehicle.variants, "Variant NAME=soft|hard, NAME one of Kpz Kpy Csz Csy (repeatable)");
  c->add_option("--y0-mm", sim->y0_mm, "Initial lateral displacement of all wheelsets in mm")->capture_default_str();
  c->add_option("--every", sim->every, "Write every N-th tick to the CSV")->capture_default_str();
  c->add_option("--csv", sim->csv, "Write CSV to FILE, or - for standard output (default: a summary)");
  c->add_option("--irregularity", sim->irregularity.name,
                "Track irregularity: german-low, german-high (generated from the spectrum) or FILE.csv (measured)");
  c->add_option("--seed", sim->irregularity.seed, "Seed of the generated irregularity")->capture_default_str();
  c->callback([sim, radius, radius_opt, &exit_status] {
    if (const std::string e = contradicting_variants(sim->vehicle.variants); !e.empty())
      return usage_error(exit_status, "simulate", e);
    if (radius_opt->count() > 0) sim->radius_m = *radius;
    exit_status = run_simulate(*sim, stdout, stderr);
  });
}

void add_params_command(CLI::App& app, int& exit_status) {
  auto name = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("params", "Print a built-in parameter set as a TOML file to edit");
  c->add_option("vehicle", *name, "default or manchester")->required();
  c->callback([name, &exit_status] {
    if (*name != "default" && *name != "manchester")
      return usage_error(exit_status, "params", fmt::format("'{}' is not a built-in set (default, manchester)", *name));
    vehicle_data::VehicleChoice choice;
    choice.vehicle = *name;
    const std::string toml = vehicle_data::vehicle_params_to_toml(vehicle_data::resolve_vehicle(choice).params, *name);
    if (const std::string e = files::write_output("-", toml, stdout); !e.empty()) {
      fmt::print(stderr, "derail params: {}\n", e);
      exit_status = 1;
      return;
    }
    exit_status = 0;
  });
}

}  // namespace derail::cli
