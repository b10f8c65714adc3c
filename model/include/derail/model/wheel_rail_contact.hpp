#pragma once
// Wheel-rail contact of one wheelset, the conical model: a rigid conical wheelset on two flexible
// knife-edge rails (the profile model: profile_contact.hpp). The types below are shared by both.
//
// Per wheel (side sign s = +1 left, -1 right; a = half contact spacing; y_r = wheelset lateral
// position relative to the mean rail position):
//   rolling radius     r = r0 + s lambda y_r
//   rail compression   d = z_rail - z - s a phi + s lambda y_r     (the cone lifts the side it rolls on)
//   vertical force     Q = max(0, Q0 + k_r d + c_r d')             (Q <= 0: the wheel has lifted)
//   creepages, V_ref = max(V, creep reference speed), kappa > 0 for a left-hand curve:
//     xi_x  = (-s V lambda y_r / r0 - s a psi' - s a V kappa) / V_ref
//     xi_y  = (y_r' + r0 phi' - V psi) / V_ref
//     xi_sp = (-s V lambda / r0 + psi' + V kappa) / V_ref
//   Kalker:  Fx = -f11 xi_x ; Fy = -f22 xi_y - f23 xi_sp ; Mz = f23 xi_y - f33 xi_sp, with the
//            coefficients scaled from the static load as (Q/Q0)^(2/3), Q/Q0, (Q/Q0)^(4/3)
//            (the Hertz ellipse grows as Q^(1/3)).
//   heuristic saturation (if chosen): Fx, Fy, Mz times alpha(|F|/(mu Q))  (heuristic_creep.hpp)
//   tread normal force, lateral part: -Q (s lambda + phi)   (contact angle tan = lambda, rolled with
//            the wheelset: this is the cone's gravitational stiffness)
//   roll moment: s a (Q - Q0) - y_r Q + r0 F_lat   (the loads act at the rails, y_r from the
//            wheelset's centre: a wheelset shifted sideways carries its load off-centre)
//   flange (dead band delta_f): e = s (y - y_rail,side) - delta_f; if e > 0 the rail pushes back
//            with -s max(0, k_f e + c_f e')
// Y of the wheel = the rail's lateral force on it (creep + normal + flange) measured positive
// toward the track centre line: Y = -s F_y.
//
// Low speed: dividing slip velocities by max(V, V_ref) turns the creep law into a stiff viscous
// contact below V_ref (as the real contact's static friction holds the wheel); at standstill no
// term depends on V any more and a wheelset at rest stays at rest.
#include <array>

#include "derail/model/hertz_contact.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::model {

struct ContactParams {
  double wheel_radius_m;
  double conicity;
  double half_contact_spacing_m;
  double friction_coefficient;
  double static_wheel_load_N;
  CreepCoefficients creep_at_static_load;
  double rail_vertical_stiffness_N_per_m;
  double rail_vertical_damping_Ns_per_m;
  double flange_clearance_m;
  double flange_stiffness_N_per_m;
  double flange_damping_Ns_per_m;
  double creep_reference_speed_mps;
  CreepLaw creep_law;
  double cone_sin, cone_cos;  // of the cone's contact angle, atan(lambda)

  static ContactParams from(const VehicleParams& p, double static_wheel_load_N);
};

struct WheelsetMotion {
  double y_m, z_m, roll_rad, yaw_rad;
  double y_mps, z_mps, roll_radps, yaw_radps;
};

struct WheelRailForces {
  double Y_N;        // toward the track centre line
  double Q_N;        // >= 0
  double creep_x_N;  // longitudinal creep force (rail on wheel, +x)
  // The steepest loaded patch's contact angle (the flange's when flanging), as sine and cosine:
  // the outputs turn it into an angle once per tick.
  double contact_sin, contact_cos;
  bool lifted;
  bool flange_contact;
};

struct WheelsetContact {
  // Generalised forces of both rails on the wheelset, as deviations from the static state.
  double force_y_N, force_z_N, moment_x_Nm, moment_z_Nm;
  std::array<WheelRailForces, kSides> wheel;
  bool beyond_table;  // profile contact: a wheel's shift is past its contact table (see ModelStatus)
};

// `rail` carries the irregularities already advanced to the evaluation time.
WheelsetContact wheelset_contact(const ContactParams& c, const WheelsetMotion& m, const TrackPoint& rail,
                                 double speed_mps, double curvature_per_m);

// The same for `count` wheelsets at once (at most kWheelsets; motion, rail, curvature_per_m and
// out hold `count` each), bit for bit what each gives alone: the derivative's form.
void wheelset_contacts(const ContactParams& c, int count, const WheelsetMotion* motion, const TrackPoint* rail,
                       double speed_mps, const double* curvature_per_m, WheelsetContact* out);

// The flange force magnitude for penetration e beyond the dead band and its rate (0 when not touching).
double flange_force_N(const ContactParams& c, double penetration_m, double penetration_rate_mps);

}  // namespace derail::model
