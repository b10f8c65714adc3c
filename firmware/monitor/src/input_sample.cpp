#include "derail/monitor/input_sample.hpp"

#include <cmath>

#include "derail/model/physical_constants.hpp"

namespace derail::monitor {
namespace {

// As the interface carries them: km/h and mm (io/derail.dbc), converted as the edges convert.
constexpr double kMaxSpeed_kmh = 655.35;
constexpr double kMaxCant_mm = 655.35;
constexpr double kMaxPreviewCant_mm = 255.0;

bool inside(double value, InputRange r) { return std::isfinite(value) && value >= r.min && value <= r.max; }

}  // namespace

const InputRanges kInputRanges{
    .speed_mps = {0.0, model::kmh_to_mps(kMaxSpeed_kmh)},
    .accel_mps2 = {-32.768, 32.767},
    .curvature_per_m = {-0.8388608, 0.8388607},
    .cant_m = {0.0, kMaxCant_mm * 1e-3},
    .preview_distance_m = {0.0, 32767.5},
    .preview_curvature_per_m = {-0.8388608, 0.8388607},
    .preview_cant_m = {0.0, kMaxPreviewCant_mm * 1e-3},
};

bool within_ranges(const InputSample& s, const InputRanges& r) {
  if (s.motion && !(inside(s.motion->speed_mps, r.speed_mps) && inside(s.motion->accel_mps2, r.accel_mps2)))
    return false;
  if (s.geometry && !(inside(s.geometry->curvature_per_m, r.curvature_per_m) && inside(s.geometry->cant_m, r.cant_m)))
    return false;
  if (s.preview &&
      !(inside(s.preview->distance_m, r.preview_distance_m) &&
        inside(s.preview->curvature_per_m, r.preview_curvature_per_m) && inside(s.preview->cant_m, r.preview_cant_m)))
    return false;
  return true;
}

}  // namespace derail::monitor
