#pragma once
// Wheel-rail contact of one wheelset with real wheel and rail profiles, from a contact-geometry
// table (contact_geometry.hpp): a lookup by each wheel's lateral shift against its rail, then
// closed-form expressions, nothing iterated (docs/physics.md, "Profile contact").
//
// Per wheel (side sign s = +1 left, -1 right), with y_s = y - y_rail,s its shift against its rail,
// and per patch k of the table at y_s (q outward position, r rolling radius, delta contact angle,
// B rigid height, lever l = s q - y_s from the wheelset's centre):
//   vertical interference  e = e_static,s + z_rail,s - z - phi l + B      (> 0: pressed together)
//   normal approach        a = e cos(delta), against the undeflected rail
//   normal forces: each patch is a Hertz layer of stiffness k_H (linearised at the centred static
//     load) between the wheel and the rail head, which sits on the track's vertical and lateral
//     support (compliances C = diag(1/k_l, 1/k_v) in (y, z)); with n_k = (-s sin, cos) the patch
//     normals, (1/k_H I + M) N = a with M_kj = n_k . C n_j: the load shares by approach and
//     compliance, the common rail head counted once. A patch whose force comes out negative is
//     dropped and the other solved alone. Damping: N += c_n a', c_n = 1/(sin^2/c_l + cos^2/c_v).
//   Hertz at the actual load: sqrt(ab) = hertz_scale (N/E*)^(1/3); Kalker's coefficients at the
//     patch's a/b (kalker_table.hpp): f11 = G ab C11, f22 = G ab C22, f23 = G (ab)^1.5 C23,
//     f33 = G (ab)^2 C33.
//   spin of the wheelset: not a state; the one at which the patches' longitudinal creep torques
//     about the axle balance with Kalker's linear coefficients (no traction or braking):
//     Omega = sum f11 r u / sum f11 r^2, u = V - (psi' + V kappa) l. On a tread it is V/r0 to
//     first order; on one flange it follows the flange's rolling radius.
//   creepages in the contact plane (tangent t = (cos, s sin) in (y, z)), V_ref = max(V, V_c):
//     xi_x  = (u - Omega r) / V_ref
//     xi_t  = ((y_s' + r phi' - V psi) cos + s (z' + phi' l - z_rail,s') sin) / V_ref
//     xi_sp = ((psi' + V kappa) cos - s Omega sin) / V_ref
//   Kalker: Fx = -f11 xi_x, Ft = -f22 xi_t - f23 xi_sp, Mn = f23 xi_t - f33 xi_sp; the heuristic
//     saturation with beta = |(Fx, Ft)| / (mu N) if chosen.
//   forces on the wheel in the track plane: lateral Ft cos - s N sin, vertical s Ft sin + N cos;
//     Q = the sum of the vertical ones (normal and tangential: the rail's whole vertical force),
//     Y = -s (the sum of the lateral ones), positive toward the track centre.
// On the wheelset (deviations from the static state at rest): F_y = sum lateral, F_z = sum Q -
// (the static pair's), M_x = sum (l vertical + r lateral), M_z = sum (-l Fx + Mn cos).
#include <array>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/kalker_table.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/model/wheel_index.hpp"
#include "derail/model/wheel_rail_contact.hpp"

namespace derail::model {

struct ProfileContactParams {
  const ContactGeometry* geometry = nullptr;
  KalkerTable kalker{0.25};
  double inverse_contact_modulus_per_Pa = 0.0;  // 1 / E*
  double shear_modulus_Pa = 0.0;
  double hertz_compliance_m_per_N = 0.0;  // 1 / k_H
  double rail_vertical_compliance_m_per_N = 0.0;
  double rail_lateral_compliance_m_per_N = 0.0;
  double rail_vertical_damping_Ns_per_m = 0.0;
  double rail_lateral_damping_Ns_per_m = 0.0;
  double friction_coefficient = 0.0;
  double creep_reference_speed_mps = 0.0;
  CreepLaw creep_law = CreepLaw::heuristic;
  double centre_rolling_radius_m = 0.0;                // the spin's radius when nothing touches
  std::array<double, kSides> static_interference_m{};  // e_static per side: Q = Q0 at rest, centred
  double static_vertical_force_N = 0.0;                // Q_L + Q_R at rest, centred: what F_z is measured from

  // `geometry` must outlive the parameters (constant data, or a table the host keeps: never copied).
  static ProfileContactParams from(const VehicleParams& p, double static_wheel_load_N, const ContactGeometry& geometry);
};

// The sine of 45 degrees: a loaded patch at least this steep is a flange contact.
inline constexpr double kFlangeContactSin = 0.70710678118654752;

// `rail` carries the irregularities already advanced to the evaluation time.
WheelsetContact profile_wheelset_contact(const ProfileContactParams& c, const WheelsetMotion& m, const TrackPoint& rail,
                                         double speed_mps, double curvature_per_m);

// The same for `count` wheelsets at once (at most kWheelsets; motion, rail, curvature_per_m and
// out hold `count` each), bit for bit what each gives alone: the derivative's form, whose
// wheelsets' computations then overlap.
void profile_wheelset_contacts(const ProfileContactParams& c, int count, const WheelsetMotion* motion,
                               const TrackPoint* rail, double speed_mps, const double* curvature_per_m,
                               WheelsetContact* out);

// The same contact of one wheelset with every patch's intermediate values kept: the phases of
// profile_wheelset_contact (look-up and approaches, normal forces, Hertz and spin, creep forces,
// saturation, sums), run on one wheelset, the same functions in the same order, so `contact` is
// bit for bit what profile_wheelset_contact gives. For inspection off the tick (`derail profile
// contact`, the validation); the tick never calls it.
struct ProfilePatchDetail {
  bool present = false;    // the table has this slot at the wheel's position
  bool loaded = false;     // it carries load
  double weight = 0.0;     // its fade weight (1 unless it appears in one row only)
  double lateral_m = 0.0;  // q: from the track centre line, outward
  double lever_m = 0.0;    // l = s q - y_table, from the wheelset's centre
  double rolling_radius_m = 0.0;
  double sin_angle = 0.0, cos_angle = 1.0;  // the contact angle
  double approach_m = 0.0;                  // a = e cos(delta), against the undeflected rail
  double normal_N = 0.0;
  double sqrt_ab_m = 0.0;  // Hertz: sqrt(a b) at the patch's load
  double a_over_b = 0.0;   // the ellipse's axis ratio (a along x), as Kalker's table row holds it
  KalkerCoefficients kalker{};
  double creepage_x = 0.0, creepage_t = 0.0, creepage_spin_per_m = 0.0;
  double fx_N = 0.0, ft_N = 0.0, mn_Nm = 0.0;  // after the saturation, if the law has one
};
struct ProfileWheelDetail {
  std::array<ProfilePatchDetail, kContactPointsPerWheel> patch{};
  double table_shift_m = 0.0;
};
struct ProfileWheelsetDetail {
  WheelsetContact contact{};
  std::array<ProfileWheelDetail, kSides> wheel{};
  double spin_radps = 0.0;
  double reference_speed_mps = 0.0;  // V_ref = max(V, V_c): the creepages' divisor
};
ProfileWheelsetDetail profile_wheelset_contact_detail(const ProfileContactParams& c, const WheelsetMotion& m,
                                                      const TrackPoint& rail, double speed_mps, double curvature_per_m);

}  // namespace derail::model
