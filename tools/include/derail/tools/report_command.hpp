#pragma once
// `derail report --out DIR`: the paper's figure set-ups, the critical speeds, and a Markdown summary
// that sets our results beside the paper's stated conclusions.
#include <cstdio>
#include <string>

#include "derail/vehicle_data/vehicle_choice.hpp"

namespace derail::tools {

struct ReportOptions {
  std::string out_dir;
  vehicle_data::VehicleChoice vehicle;
  double step_kmh = 25.0;  // speed step of the figure sweeps
  int threads = 0;
  bool quiet = false;  // no progress on standard error (shown only on a terminal)
};

int run_report_command(const ReportOptions& o, std::FILE* out, std::FILE* err);

}  // namespace derail::tools
