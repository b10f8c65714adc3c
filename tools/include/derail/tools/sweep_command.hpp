#pragma once
// `derail sweep`: speed sweeps with a table on stdout, CSV and plot files.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "derail/tools/gnuplot_plot.hpp"
#include "derail/tools/irregularity_choice.hpp"
#include "derail/tools/speed_sweep.hpp"
#include "derail/vehicle_data/vehicle_choice.hpp"

namespace derail::tools {

struct SweepOptions {
  SweepPlan plan;
  TrackCase track;
  vehicle_data::VehicleChoice vehicle;
  IrregularityChoice irregularity;
  std::optional<int> figure;
  int threads = 0;
  std::string csv;
  std::string plot;
  bool progress = true;  // shown only on a terminal (progress.hpp); --quiet: false
};

int run_sweep_command(const SweepOptions& o, std::FILE* out, std::FILE* err);

// One plot series per (variant, creep law): leading outer wheel's max Y/Q against speed.
std::vector<PlotSeries> sweep_series(const std::vector<SweepResult>& results);

}  // namespace derail::tools
