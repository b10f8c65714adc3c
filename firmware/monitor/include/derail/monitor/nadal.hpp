#pragma once
// Nadal's flange-climb limit: the largest Y/Q a flanging wheel can carry before it climbs the
// rail, Y/Q = (tan d - mu) / (1 + mu tan d), d the flange angle, mu the wheel-rail friction.
// 70 deg / 0.36 gives the classic 1.2; 60 deg / 0.4 about 0.8 (docs/criteria.md).
#include <cmath>
#include <limits>

#include "derail/model/deterministic_math.hpp"
#include "derail/model/physical_constants.hpp"

namespace derail::monitor {

// Domain: 0 < flange_angle_deg < 90, mu >= 0, both finite. Outside it the result is a quiet NaN
// (no exceptions, no errno reliance): callers validate the configuration at start-up.
inline double nadal_limit(double flange_angle_deg, double mu) {
  if (!std::isfinite(flange_angle_deg) || !std::isfinite(mu) || !(flange_angle_deg > 0.0) ||
      !(flange_angle_deg < 90.0) || !(mu >= 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double tan_d = model::deterministic_tan(flange_angle_deg * (model::kPi / 180.0));  // same bits everywhere
  return (tan_d - mu) / (1.0 + mu * tan_d);
}

// The same for a contact angle in radians, as the model reports the flanging wheel's live angle
// (TickOutput::flanging_contact_angle_rad). Domain 0 < angle < pi/2, mu >= 0, else a quiet NaN.
inline double nadal_limit_rad(double contact_angle_rad, double mu) {
  if (!std::isfinite(contact_angle_rad) || !std::isfinite(mu) || !(contact_angle_rad > 0.0) ||
      !(contact_angle_rad < 0.5 * model::kPi) || !(mu >= 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double tan_d = model::deterministic_tan(contact_angle_rad);
  return (tan_d - mu) / (1.0 + mu * tan_d);
}

}  // namespace derail::monitor
