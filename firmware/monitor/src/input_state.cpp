#include "derail/monitor/input_state.hpp"

#include <cmath>

namespace derail::monitor {
namespace {
double age_s(std::int64_t now_ns, std::int64_t then_ns) { return static_cast<double>(now_ns - then_ns) * 1e-9; }
}  // namespace

void InputState::on_motion(const MotionInput& in, std::int64_t rx_ns) {
  if (!in.valid || !std::isfinite(in.speed_mps) || in.speed_mps < 0.0) return;
  latest_.have_speed = true;
  latest_.speed_mps = in.speed_mps;
  latest_.accel_mps2 = std::isfinite(in.accel_mps2) ? in.accel_mps2 : 0.0;
  speed_ns_ = rx_ns;
}

void InputState::on_geometry(const GeometryInput& in, std::int64_t rx_ns) {
  if (!in.valid || !std::isfinite(in.curvature_per_m) || !std::isfinite(in.cant_m)) return;
  latest_.have_geometry = true;
  latest_.curvature_per_m = in.curvature_per_m;
  latest_.cant_m = in.cant_m;
  geometry_ns_ = rx_ns;
}

void InputState::on_preview(const PreviewInputSample& in, std::int64_t rx_ns) {
  if (!std::isfinite(in.distance_m) || !std::isfinite(in.curvature_per_m) || !std::isfinite(in.cant_m)) return;
  latest_.preview = {true, in.distance_m, in.curvature_per_m, in.cant_m, rx_ns};
}

InputSnapshot InputState::snapshot(std::int64_t now_ns) const {
  InputSnapshot s = latest_;
  const bool started = start_ns_ != INT64_MIN;
  if (s.have_speed) {
    s.speed_age_s = age_s(now_ns, speed_ns_);
    s.speed_stale = s.speed_age_s > limits_.speed_stale_s;
    s.untrusted = s.speed_age_s > limits_.untrusted_after_s;
  } else if (started) {
    s.speed_stale = age_s(now_ns, start_ns_) > limits_.speed_stale_s;
  }
  if (s.have_geometry) {
    s.geometry_age_s = age_s(now_ns, geometry_ns_);
    s.geometry_stale = s.geometry_age_s > limits_.geometry_stale_s;
  } else if (started) {
    s.geometry_stale = age_s(now_ns, start_ns_) > limits_.geometry_stale_s;
  }
  // A preview is about a place ahead; it stays valid until the vehicle passes it (track follower).
  return s;
}

}  // namespace derail::monitor
