#pragma once
// The quasi-static flange-climb rig (tests/model/flange_climb_nadal_test.cpp says what it claims;
// the validation report shows its numbers): one wheelset of the default vehicle with profile
// contact (the model's own contact function), its right wheel held off its rail (its rail 20 mm
// lower), so that the left wheel carries the whole vertical load P = Q0 (constant Q); roll and yaw
// held, the yaw at a large angle of attack toward the rail (40 mrad) so that the creep force is
// saturated against the climb as Nadal assumes; the rail as stiff laterally as vertically (Nadal's
// rail does not give way); lateral and vertical dampers of the rig (2e5 N s/m). The lateral force
// H grows from 0.3 P at 0.02 P per second; y and z are integrated by RK4 at 0.1 ms. The wheel has
// climbed when it runs past the table's largest contact angle and off up the flange (y beyond 8 mm).
#include <cmath>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/profile_contact.hpp"
#include "derail/model/vehicle_dynamics.hpp"

namespace derail::reference {

struct FlangeClimbResult {
  bool ready = false;  // the vehicle's contact was set up
  bool climbed = false;
  bool right_wheel_lifted = true;  // held off its rail throughout
  double largest_contact_angle_rad = 0.0;
  double friction = 0.0;
  double nadal_dq = 0.0;    // (tan d - mu) / (1 + mu tan d) of the largest angle
  double largest_dq = 0.0;  // the wheel's largest Y/Q on the way (after 2 s)
  double q_at_largest_N = 0.0;
  double load_N = 0.0;              // P
  double lateral_at_climb_N = 0.0;  // H when it climbed
};

inline FlangeClimbResult run_quasi_static_flange_climb() {
  using namespace derail::model;
  FlangeClimbResult r;
  VehicleParams p = default_high_speed_vehicle();
  p.flange_stiffness_N_per_m = p.rail_vertical_stiffness_N_per_m;
  const VehicleDynamics d(p);
  r.ready = d.contact_ready();
  if (!r.ready) return r;
  const ProfileContactParams& c = d.profile_contact_params();
  const double P = d.static_wheel_load_N();
  r.load_N = P;
  const double mass = p.wheelset_mass_kg, yaw = 0.04, speed = 20.0, damping = 2e5;
  TrackPoint rail{};
  rail.rail_vertical_m[1] = -0.02;
  struct Rates {
    double ay, az;
  };
  const auto rates = [&](double y, double z, double yd, double zd, double H) {
    const WheelsetContact w =
        profile_wheelset_contact(c, WheelsetMotion{y, z, 0.0, yaw, yd, zd, 0.0, 0.0}, rail, speed, 0.0);
    const double vertical = w.force_z_N + c.static_vertical_force_N;  // the rails' whole vertical force
    return Rates{(w.force_y_N + H - damping * yd) / mass, (vertical - P - damping * zd) / mass};
  };
  double best = 0.0;
  for (const ContactGeometryRow& row : c.geometry->row_span())
    for (int k = 0; k < kContactPointsPerWheel; ++k)
      if ((row.present[0] >> k) & 1u)
        best = std::fmax(best, std::atan2(row.patch[0][k].sin_angle, row.patch[0][k].cos_angle));
  r.largest_contact_angle_rad = best;
  r.friction = p.friction_coefficient;
  r.nadal_dq = (std::tan(best) - r.friction) / (1.0 + r.friction * std::tan(best));

  double y = 6.0e-3, z = 0.0, yd = 0.0, zd = 0.0, H = 0.3 * P;
  const double h = 1e-4, growth_N_per_s = 0.02 * P;
  for (long k = 0; k < 1'000'000; ++k) {
    const WheelsetContact w =
        profile_wheelset_contact(c, WheelsetMotion{y, z, 0.0, yaw, yd, zd, 0.0, 0.0}, rail, speed, 0.0);
    const WheelRailForces& left = w.wheel[0];
    r.right_wheel_lifted = r.right_wheel_lifted && w.wheel[1].lifted;
    if (static_cast<double>(k) * h > 2.0 && !left.lifted && left.Y_N / left.Q_N > r.largest_dq) {
      r.largest_dq = left.Y_N / left.Q_N;
      r.q_at_largest_N = left.Q_N;
    }
    if (y > 8e-3) {
      r.climbed = true;
      break;
    }
    const Rates k1 = rates(y, z, yd, zd, H);
    const Rates k2 = rates(y + 0.5 * h * yd, z + 0.5 * h * zd, yd + 0.5 * h * k1.ay, zd + 0.5 * h * k1.az,
                           H + 0.5 * h * growth_N_per_s);
    const Rates k3 = rates(y + 0.5 * h * (yd + 0.5 * h * k1.ay), z + 0.5 * h * (zd + 0.5 * h * k1.az),
                           yd + 0.5 * h * k2.ay, zd + 0.5 * h * k2.az, H + 0.5 * h * growth_N_per_s);
    const Rates k4 = rates(y + h * (yd + 0.5 * h * k2.ay), z + h * (zd + 0.5 * h * k2.az), yd + h * k3.ay,
                           zd + h * k3.az, H + h * growth_N_per_s);
    y += h / 6.0 * (yd + 2.0 * (yd + 0.5 * h * k1.ay) + 2.0 * (yd + 0.5 * h * k2.ay) + (yd + h * k3.ay));
    z += h / 6.0 * (zd + 2.0 * (zd + 0.5 * h * k1.az) + 2.0 * (zd + 0.5 * h * k2.az) + (zd + h * k3.az));
    yd += h / 6.0 * (k1.ay + 2.0 * k2.ay + 2.0 * k3.ay + k4.ay);
    zd += h / 6.0 * (k1.az + 2.0 * k2.az + 2.0 * k3.az + k4.az);
    H += h * growth_N_per_s;
  }
  r.lateral_at_climb_N = H;
  return r;
}

}  // namespace derail::reference
