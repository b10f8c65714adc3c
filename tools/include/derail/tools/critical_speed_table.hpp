#pragma once
// Critical speeds of a vehicle and each of its soft/hard variants, as a table.
#include <functional>
#include <string>
#include <vector>

#include "derail/model/vehicle_params.hpp"
#include "derail/tools/critical_speed.hpp"

namespace derail::tools {

struct CriticalSpeedRow {
  std::string variant;  // "nominal", "Kpz=soft", ...
  LinearCriticalSpeed linear;
  NonlinearCriticalSpeed nonlinear;
};

// The table's jobs: two (linear, non-linear) for the nominal vehicle and each of its 8 variants.
constexpr int kCriticalSpeedJobs = 2 * (1 + 4 * 2);

// `contact_table`: the vehicle's loaded table, as model::Vehicle's (null: the built-in one).
// `job_done` after each of the kCriticalSpeedJobs jobs, from the worker threads (thread-safe).
std::vector<CriticalSpeedRow> critical_speed_table(const model::VehicleParams& base, const CriticalSpeedSearch& search,
                                                   int threads, const model::ContactGeometry* contact_table = nullptr,
                                                   const std::function<void()>& job_done = {});
std::string critical_speed_csv(const std::vector<CriticalSpeedRow>& rows);
std::string critical_speed_text(const std::vector<CriticalSpeedRow>& rows, const CriticalSpeedSearch& search);

}  // namespace derail::tools
