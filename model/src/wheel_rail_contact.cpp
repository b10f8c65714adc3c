#include "derail/model/wheel_rail_contact.hpp"

#include <array>
#include <cmath>

#include "derail/model/deterministic_math.hpp"
#include "derail/model/heuristic_creep.hpp"

namespace derail::model {

ContactParams ContactParams::from(const VehicleParams& p, double static_wheel_load_N) {
  ContactParams c{};
  c.wheel_radius_m = p.wheel_radius_m;
  c.conicity = p.conicity;
  c.half_contact_spacing_m = p.half_contact_spacing_m;
  c.friction_coefficient = p.friction_coefficient;
  c.static_wheel_load_N = static_wheel_load_N;
  const HertzEllipse e =
      hertz_ellipse(static_wheel_load_N, p.wheel_radius_m, p.rail_crown_radius_m, p.youngs_modulus_Pa, p.poisson_ratio);
  c.creep_at_static_load = creep_coefficients(e, p.youngs_modulus_Pa, p.poisson_ratio);
  c.rail_vertical_stiffness_N_per_m = p.rail_vertical_stiffness_N_per_m;
  c.rail_vertical_damping_Ns_per_m = p.rail_vertical_damping_Ns_per_m;
  c.flange_clearance_m = p.flange_clearance_m;
  c.flange_stiffness_N_per_m = p.flange_stiffness_N_per_m;
  c.flange_damping_Ns_per_m = p.flange_damping_Ns_per_m;
  c.creep_reference_speed_mps = p.creep_reference_speed_mps;
  c.creep_law = p.creep_law;
  const double angle = deterministic_atan(p.conicity);
  c.cone_sin = deterministic_sin(angle);
  c.cone_cos = deterministic_cos(angle);
  return c;
}

double flange_force_N(const ContactParams& c, double penetration_m, double penetration_rate_mps) {
  if (penetration_m <= 0.0) return 0.0;
  const double f = c.flange_stiffness_N_per_m * penetration_m + c.flange_damping_Ns_per_m * penetration_rate_mps;
  return f > 0.0 ? f : 0.0;  // a rail pushes, never pulls
}

namespace {

// One wheel between the phases below: its load, creepages and creep forces.
struct ConeWheel {
  double Q, load_ratio, cube_root;
  double xi_x, xi_sp;
  double fx, fy, mz;
  bool lifted;
};

struct ConeWheelset {
  std::array<ConeWheel, kSides> wheel;
  double y_r, y_r_rate, xi_y;
};

// The wheels' loads and creepages.
void loads_and_creepages(const ContactParams& c, const WheelsetMotion& m, const TrackPoint& rail, double V,
                         double curvature_per_m, ConeWheelset& ws) {
  const double v_ref = V > c.creep_reference_speed_mps ? V : c.creep_reference_speed_mps;
  const double r0 = c.wheel_radius_m;
  const double lambda = c.conicity;
  const double a = c.half_contact_spacing_m;
  const double q0 = c.static_wheel_load_N;
  const double y_rail_mean = 0.5 * (rail.rail_lateral_m[0] + rail.rail_lateral_m[1]);
  const double y_rail_mean_rate = 0.5 * (rail.rail_lateral_rate_mps[0] + rail.rail_lateral_rate_mps[1]);
  ws.y_r = m.y_m - y_rail_mean;
  ws.y_r_rate = m.y_mps - y_rail_mean_rate;
  // Lateral creepage is the same on both wheels.
  ws.xi_y = (ws.y_r_rate + r0 * m.roll_radps - V * m.yaw_rad) / v_ref;
  for (int side = 0; side < kSides; ++side) {
    const double s = side_sign(side);
    ConeWheel& w = ws.wheel[static_cast<unsigned>(side)];
    const double compression = rail.rail_vertical_m[side] - m.z_m - s * a * m.roll_rad + s * lambda * ws.y_r;
    const double compression_rate =
        rail.rail_vertical_rate_mps[side] - m.z_mps - s * a * m.roll_radps + s * lambda * ws.y_r_rate;
    const double q_raw =
        q0 + c.rail_vertical_stiffness_N_per_m * compression + c.rail_vertical_damping_Ns_per_m * compression_rate;
    w.lifted = !(q_raw > 0.0);
    w.Q = w.lifted ? 0.0 : q_raw;
    w.load_ratio = w.Q / q0;
    w.xi_x = (-s * V * lambda * ws.y_r / r0 - s * a * m.yaw_radps - s * a * V * curvature_per_m) / v_ref;
    w.xi_sp = (-s * V * lambda / r0 + m.yaw_radps + V * curvature_per_m) / v_ref;
  }
}

// Kalker's creep forces at the wheels' loads (the coefficients scaled from the static load), with
// the heuristic saturation if chosen.
void creep_forces(const ContactParams& c, ConeWheelset& ws) {
  const CreepCoefficients& f = c.creep_at_static_load;
  for (ConeWheel& w : ws.wheel) {
    w.fx = 0.0;
    w.fy = 0.0;
    w.mz = 0.0;
    if (!(w.Q > 0.0)) continue;
    const double s11 = w.cube_root * w.cube_root;   // ab ~ Q^(2/3)
    const double s23 = w.load_ratio;                // (ab)^1.5 ~ Q
    const double s33 = w.load_ratio * w.cube_root;  // (ab)^2 ~ Q^(4/3)
    w.fx = -f.f11_N * s11 * w.xi_x;
    w.fy = -f.f22_N * s11 * ws.xi_y - f.f23_Nm * s23 * w.xi_sp;
    w.mz = f.f23_Nm * s23 * ws.xi_y - f.f33_Nm2 * s33 * w.xi_sp;
    if (c.creep_law == CreepLaw::heuristic) {
      const double beta = std::sqrt(w.fx * w.fx + w.fy * w.fy) / (c.friction_coefficient * w.Q);
      const double alpha = heuristic_saturation(beta);
      w.fx *= alpha;
      w.fy *= alpha;
      w.mz *= alpha;
    }
  }
}

// The normal and flange forces, and the sums on the wheelset.
void cone_wheelset_forces(const ContactParams& c, const WheelsetMotion& m, const TrackPoint& rail,
                          const ConeWheelset& ws, WheelsetContact& out) {
  const double r0 = c.wheel_radius_m;
  const double lambda = c.conicity;
  const double a = c.half_contact_spacing_m;
  const double q0 = c.static_wheel_load_N;
  out = WheelsetContact{};
  for (int side = 0; side < kSides; ++side) {
    const double s = side_sign(side);
    const ConeWheel& cw = ws.wheel[static_cast<unsigned>(side)];
    WheelRailForces& w = out.wheel[static_cast<unsigned>(side)];
    w.lifted = cw.lifted;
    const double Q = cw.Q;
    const double normal_lateral = -Q * (s * lambda + m.roll_rad);

    const double penetration = s * (m.y_m - rail.rail_lateral_m[side]) - c.flange_clearance_m;
    const double penetration_rate = s * (m.y_mps - rail.rail_lateral_rate_mps[side]);
    const double flange = flange_force_N(c, penetration, penetration_rate);
    w.flange_contact = penetration > 0.0;
    const double flange_lateral = -s * flange;

    const double lateral = cw.fy + normal_lateral + flange_lateral;
    w.Y_N = -s * lateral;
    w.Q_N = Q;
    w.creep_x_N = cw.fx;
    w.contact_sin = c.cone_sin;
    w.contact_cos = c.cone_cos;

    out.force_y_N += lateral;
    out.force_z_N += Q - q0;
    out.moment_x_Nm += s * a * (Q - q0) - ws.y_r * Q + r0 * lateral;
    out.moment_z_Nm += -s * a * cw.fx + cw.mz;
  }
}

// Each phase for every one of the N wheelsets before the next (their cube roots, square roots and
// divisions overlap); per wheelset the same operations in the same order as one alone.
template <int N>
void cone_contacts(const ContactParams& c, const WheelsetMotion* motion, const TrackPoint* rail, double V,
                   const double* curvature_per_m, WheelsetContact* out) {
  std::array<ConeWheelset, N> scratch;  // NOLINT(cppcoreguidelines-pro-type-member-init): each phase sets it
  for (int i = 0; i < N; ++i)
    loads_and_creepages(c, motion[i], rail[i], V, curvature_per_m[i], scratch[static_cast<unsigned>(i)]);
  for (ConeWheelset& ws : scratch) {
    for (ConeWheel& w : ws.wheel) w.cube_root = w.Q > 0.0 ? deterministic_cbrt(w.load_ratio) : 0.0;
  }
  for (ConeWheelset& ws : scratch) creep_forces(c, ws);
  for (int i = 0; i < N; ++i) cone_wheelset_forces(c, motion[i], rail[i], scratch[static_cast<unsigned>(i)], out[i]);
}

}  // namespace

WheelsetContact wheelset_contact(const ContactParams& c, const WheelsetMotion& m, const TrackPoint& rail,
                                 double speed_mps, double curvature_per_m) {
  WheelsetContact out;  // NOLINT(cppcoreguidelines-pro-type-member-init): the call sets all of it
  cone_contacts<1>(c, &m, &rail, speed_mps, &curvature_per_m, &out);
  return out;
}

void wheelset_contacts(const ContactParams& c, int count, const WheelsetMotion* motion, const TrackPoint* rail,
                       double speed_mps, const double* curvature_per_m, WheelsetContact* out) {
  if (count == kWheelsets) {
    cone_contacts<kWheelsets>(c, motion, rail, speed_mps, curvature_per_m, out);
    return;
  }
  for (int i = 0; i < count && i < kWheelsets; ++i)
    cone_contacts<1>(c, motion + i, rail + i, speed_mps, curvature_per_m + i, out + i);
}

}  // namespace derail::model
