#pragma once
// Critical speeds of a vehicle and each of its soft/hard variants, as a table.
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

// `contact_table`: the vehicle's loaded table, as model::Vehicle's (null: the built-in one).
std::vector<CriticalSpeedRow> critical_speed_table(const model::VehicleParams& base, const CriticalSpeedSearch& search,
                                                   int threads, const model::ContactGeometry* contact_table = nullptr);
std::string critical_speed_csv(const std::vector<CriticalSpeedRow>& rows);
std::string critical_speed_text(const std::vector<CriticalSpeedRow>& rows, const CriticalSpeedSearch& search);

}  // namespace derail::tools
