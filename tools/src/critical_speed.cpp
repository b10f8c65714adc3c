#include "derail/tools/critical_speed.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>

#include "derail/model/linearisation.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"

namespace derail::tools {

LeastDampedMode least_damped_mode(const model::VehicleParams& params, double speed_kmh,
                                  const model::ContactGeometry* contact_table) {
  model::VehicleParams p = params;
  p.creep_law = model::CreepLaw::linear;
  const model::VehicleDynamics d(p, contact_table);
  const model::TrackFrame frame =
      model::TrackFrame::from(model::TrackInput::uniform(model::kmh_to_mps(speed_kmh), 0.0, 0.0));
  auto J = std::make_unique<model::StateJacobian>();
  model::linearise(d, frame, model::StateVector::Zero(), *J);
  const Eigen::MatrixXd Jd = *J;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(Jd, true);
  const Eigen::MatrixXcd vectors = solver.eigenvectors();  // computed, returned by value: keep it alive
  LeastDampedMode best;
  best.real_per_s = -1e300;
  for (int i = 0; i < solver.eigenvalues().size(); ++i) {
    const std::complex<double> lambda = solver.eigenvalues()[i];
    // Oscillatory modes above 0.1 Hz only (one of each conjugate pair): hunting is well above it, and
    // it excludes the near-zero modes of nearly free or immovable bodies.
    if (lambda.imag() <= 2.0 * model::kPi * 0.1) continue;
    // Lateral modes only: on straight track vertical and lateral motion decouple.
    const auto v = vectors.col(i);
    double lateral = 0.0, vertical = 0.0;
    int body = -1;
    double body_amp = -1.0;
    for (int b = 0; b < model::kBodies; ++b) {
      const double y = std::abs(v[model::dof_index(b, 0)]);
      lateral += y + std::abs(v[model::dof_index(b, 4)]);
      vertical += std::abs(v[model::dof_index(b, 1)]);
      if (y > body_amp) {
        body_amp = y;
        body = b;
      }
    }
    if (lateral < vertical) continue;
    if (lambda.real() > best.real_per_s) best = {lambda.real(), lambda.imag() / (2.0 * model::kPi), body};
  }
  return best;
}

std::optional<double> first_unstable_speed_kmh(const std::function<double(double)>& real_part,
                                               const CriticalSpeedSearch& s) {
  constexpr double kScanStep_kmh = 10.0;
  double lo = s.from_kmh;
  if (real_part(lo) > 0.0) return lo;
  double hi = lo;
  for (;;) {
    if (hi >= s.to_kmh) return std::nullopt;
    const double next = std::fmin(hi + kScanStep_kmh, s.to_kmh);
    if (real_part(next) > 0.0) {
      lo = hi;
      hi = next;
      break;
    }
    hi = next;
  }
  while (hi - lo > s.resolution_kmh) {
    const double mid = 0.5 * (lo + hi);
    if (real_part(mid) > 0.0)
      hi = mid;
    else
      lo = mid;
  }
  return 0.5 * (lo + hi);
}

LinearCriticalSpeed linear_critical_speed(const model::VehicleParams& p, const CriticalSpeedSearch& s,
                                          const model::ContactGeometry* contact_table) {
  LinearCriticalSpeed r;
  const auto speed =
      first_unstable_speed_kmh([&](double v) { return least_damped_mode(p, v, contact_table).real_per_s; }, s);
  if (!speed) return r;
  const LeastDampedMode m = least_damped_mode(p, *speed, contact_table);
  r.found = true;
  r.speed_kmh = *speed;
  r.frequency_hz = m.frequency_hz;
  r.dominant_body = model::body_name(m.dominant_body);
  return r;
}

bool hunting_survives(const model::VehicleParams& params, double speed_kmh,
                      const model::ContactGeometry* contact_table) {
  model::VehicleParams p = params;
  p.creep_law = model::CreepLaw::heuristic;
  model::Vehicle v(p, contact_table);
  model::VehicleState s;
  for (int i = 0; i < model::kWheelsets; ++i) s.pos(model::VehicleState::wheelset(i), model::Dof::y) = 8e-3;
  v.set_state(s);
  const model::TrackInput in = model::TrackInput::uniform(model::kmh_to_mps(speed_kmh), 0.0, 0.0);
  constexpr int kTicks = 3000;       // 15 s
  constexpr int kWindowTicks = 600;  // the last 3 s
  double amplitude = 0.0;
  for (int k = 0; k < kTicks; ++k) {
    v.step(in);
    if (v.resets() > 0) return true;  // the motion grew until the vehicle left the rails
    if (k >= kTicks - kWindowTicks)
      amplitude = std::fmax(amplitude, std::fabs(v.state().pos(model::Body::wheelset1, model::Dof::y)));
  }
  return amplitude > 1e-3;
}

NonlinearCriticalSpeed nonlinear_critical_speed(const model::VehicleParams& p, const CriticalSpeedSearch& s,
                                                const model::ContactGeometry* contact_table) {
  NonlinearCriticalSpeed r;
  double lo = s.from_kmh, hi = s.to_kmh;
  if (hunting_survives(p, lo, contact_table)) {
    r.bound = NonlinearCriticalSpeed::Bound::below_search;
    r.speed_kmh = lo;
    return r;
  }
  if (!hunting_survives(p, hi, contact_table)) {
    r.bound = NonlinearCriticalSpeed::Bound::above_search;
    r.speed_kmh = hi;
    return r;
  }
  while (hi - lo > s.resolution_kmh) {
    const double mid = 0.5 * (lo + hi);
    if (hunting_survives(p, mid, contact_table))
      hi = mid;
    else
      lo = mid;
  }
  r.bound = NonlinearCriticalSpeed::Bound::found;
  r.speed_kmh = 0.5 * (lo + hi);
  return r;
}

}  // namespace derail::tools
