#pragma once
// Critical hunting speed on straight track.
//  - Linear: the model with linear creep is linearised about the centred equilibrium; the least
//    damped oscillatory mode's real part is followed against speed and the zero crossing found by
//    bisection (resolution below). Reports its frequency and the body with the largest lateral
//    amplitude in that mode.
//  - Nonlinear (heuristic creep, flange contact): the lowest speed at which a hunting limit cycle,
//    started by a large disturbance (every wheelset 8 mm off centre), still has a wheelset-1
//    lateral amplitude above 1 mm after 15 s; bisection between a speed where it decays and one
//    where it survives, to the resolution below.
#include <functional>
#include <optional>
#include <string>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/vehicle_params.hpp"

namespace derail::tools {

struct LinearCriticalSpeed {
  bool found = false;  // false: no crossing below the search's upper speed
  double speed_kmh = 0.0;
  double frequency_hz = 0.0;
  std::string dominant_body;  // e.g. "wheelset1", "bogie1"
};

struct NonlinearCriticalSpeed {
  enum class Bound { found, below_search, above_search } bound = Bound::above_search;
  double speed_kmh = 0.0;
};

struct CriticalSpeedSearch {
  double from_kmh = 50.0;
  double to_kmh = 800.0;
  double resolution_kmh = 1.0;
};

// Largest real part (1/s) among oscillatory eigenvalues at this speed, with its frequency and body.
struct LeastDampedMode {
  double real_per_s = 0.0;
  double frequency_hz = 0.0;
  int dominant_body = -1;
};
LeastDampedMode least_damped_mode(const model::VehicleParams& p, double speed_kmh,
                                  const model::ContactGeometry* contact_table = nullptr);

LinearCriticalSpeed linear_critical_speed(const model::VehicleParams& p, const CriticalSpeedSearch& s,
                                          const model::ContactGeometry* contact_table = nullptr);

// The search itself: the lowest speed where real_part(speed) (1/s) turns positive, by a 10 km/h scan
// and bisection to the resolution. Returns nullopt if it stays negative up to s.to_kmh.
std::optional<double> first_unstable_speed_kmh(const std::function<double(double)>& real_part,
                                               const CriticalSpeedSearch& s);
bool hunting_survives(const model::VehicleParams& p, double speed_kmh,
                      const model::ContactGeometry* contact_table = nullptr);
NonlinearCriticalSpeed nonlinear_critical_speed(const model::VehicleParams& p, const CriticalSpeedSearch& s,
                                                const model::ContactGeometry* contact_table = nullptr);

}  // namespace derail::tools
