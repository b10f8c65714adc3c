#pragma once
// Speed sweeps: for each speed, variant and creep law, run the model into the curve until steady
// and report Y/Q statistics over a window. Cases run in parallel; results do not depend on the
// number of threads (each case is a pure function of its inputs, stored at its own index).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/track/track_irregularity.hpp"
#include "derail/vehicle_data/vehicle_choice.hpp"

namespace derail::tools {

struct SweepCase {
  double speed_kmh = 0.0;
  std::string variant = "nominal";  // "nominal" or e.g. "Kpz=soft"
  model::CreepLaw creep = model::CreepLaw::heuristic;
  model::VehicleParams params{};
  const model::ContactGeometry* contact_table = nullptr;  // a loaded table, as model::Vehicle's
};

struct SweepResult {
  SweepCase c;
  double leading_outer_dq_max = 0.0;  // leading wheelset, outer wheel (1R on a left-hand curve)
  double leading_outer_dq_rms = 0.0;
  double dq_max = 0.0;  // over all wheels on the rail
  int dq_max_wheel = -1;
  double sum_y_max_N = 0.0;    // largest |Sigma Y| of any axle
  double unloading_max = 0.0;  // largest (Q0 - Q)/Q0, 1 = lift
  int unloading_max_wheel = -1;
  double flange_share = 0.0;  // share of window ticks with any flange in contact
  double lift_share = 0.0;    // share of window ticks with any wheel lifted
  long long resets = 0;       // model resets (vehicle left the rails): the case stops at the first
  // The first reset's time from the case's start, or < 0 if none. A case whose model reset is
  // invalid: its statistics are no result (the table says so instead of showing them).
  double model_reset_at_s = -1.0;
  bool valid() const { return model_reset_at_s < 0.0; }
};

struct TrackCase {
  double radius_m = 6000.0;  // > 0 left, < 0 right, 0 straight
  double cant_mm = 0.0;
  double transition_s = 5.0;  // curvature and cant ramp in over this time from straight track
  double settle_s = 10.0;     // run this long (transition included) before the window
  double window_s = 5.0;
  const track::TrackIrregularity* irregularity = nullptr;  // none if null; shared read-only by all cases
};

// One case (deterministic, allocation-free after the vehicle's construction).
SweepResult run_sweep_case(const SweepCase& c, const TrackCase& track);

// All cases on `threads` threads (0: all cores); `progress(done, total)` after each case.
std::vector<SweepResult> run_sweep(const std::vector<SweepCase>& cases, const TrackCase& track, int threads,
                                   const std::function<void(int, int)>& progress = {});

// The cases of a sweep: speeds from..to by step; variants nominal, or soft and hard of `vary`;
// creep laws as asked ("linear", "heuristic" or "both").
struct SweepPlan {
  double from_kmh = 150.0, to_kmh = 600.0, step_kmh = 25.0;
  std::optional<model::VariedParameter> vary;
  std::string creep = "heuristic";
};
std::vector<SweepCase> plan_sweep(const SweepPlan& plan, const model::VehicleParams& base,
                                  const model::ContactGeometry* contact_table = nullptr);

// CSV: header naming each column and its unit, one row per case.
std::string sweep_csv(const std::vector<SweepResult>& results);

}  // namespace derail::tools
