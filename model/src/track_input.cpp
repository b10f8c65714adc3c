#include "derail/model/track_input.hpp"

#include <cmath>

#include "derail/model/deterministic_math.hpp"

namespace derail::model {

double cant_angle_rad(double cant_height_m, double curvature_per_m, double contact_spacing_m) {
  const double angle = deterministic_asin(cant_height_m / contact_spacing_m);  // same bits on every target
  return curvature_per_m < 0.0 ? -angle : angle;
}

}  // namespace derail::model
