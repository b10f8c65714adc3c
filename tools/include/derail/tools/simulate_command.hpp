#pragma once
// `derail simulate`: one run of the model on a steady curve (or straight), CSV or a summary.
#include <cstdio>
#include <optional>
#include <string>

#include "derail/tools/irregularity_choice.hpp"
#include "derail/vehicle_data/vehicle_choice.hpp"

namespace derail::tools {

struct SimulateOptions {
  double speed_kmh = 0.0;
  std::optional<double> radius_m;  // > 0 left-hand, < 0 right-hand, none: straight
  double cant_mm = 0.0;            // outer rail raised
  double seconds = 10.0;
  vehicle_data::VehicleChoice vehicle;
  double y0_mm = 0.0;               // initial lateral displacement of every wheelset
  int every = 1;                    // write every N-th tick
  std::string csv;                  // "" summary, "-" CSV to stdout, else CSV file
  IrregularityChoice irregularity;  // none by default
};

// Checks the options; "" if fine, else a message naming the option and the reason.
std::string validate(const SimulateOptions& o);

// The exit status of a run whose model reset (the vehicle left the rails, or the model its
// validity): the run is invalid. Its CSV, if asked for, is written up to the reset tick.
inline constexpr int kInvalidRunStatus = 3;

// Runs it. Returns the process exit status (0, 1 for a file, 2 for an option or a vehicle it
// refuses, kInvalidRunStatus); messages go to `err`.
int run_simulate(const SimulateOptions& o, std::FILE* out, std::FILE* err);

// The CSV header line (without newline), in the documented column order.
std::string simulate_csv_header();

}  // namespace derail::tools
