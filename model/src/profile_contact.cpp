#include "derail/model/profile_contact.hpp"

#include <cmath>

#include "derail/model/deterministic_math.hpp"
#include "derail/model/hertz_contact.hpp"
#include "derail/model/heuristic_creep.hpp"

namespace derail::model {
namespace {

// The load of one patch of Wheel::found. Not value-initialised (the tick's hot path): lever_m is
// set for a present patch, normal_N for every patch, the rest for a loaded one, and each is read
// only where it is set.
struct Patch {
  double lever_m;   // l = s q - y_s: from the wheelset's centre to the contact point
  double normal_N;  // N >= 0
  double ab_m2, sqrt_ab_m;
  KalkerCoefficients kalker;
};

// NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): scratch, each phase sets what the next reads
struct Wheel {
  WheelPatches found;  // the table's patches, looked up in place (never copied)
  std::array<Patch, kContactPointsPerWheel> patch;
  std::array<double, kContactPointsPerWheel> approach_m, approach_rate_mps;  // a, a' (normal_forces' input)
  std::uint32_t loaded;                                                      // bit k: patch k carries load
};

// Normal forces of one wheel's patches from their approaches a against the undeflected rail and
// the approaches' rates (docs/physics.md, "Normal forces and two-point contact").
void normal_forces(const ProfileContactParams& c, const std::array<double, 2>& a_in,
                   const std::array<double, 2>& a_rate, Wheel& w) {
  // A faded patch (weight < 1, contact_geometry.hpp) presses in by its weight's share of its
  // approach: as the weight goes to 0 it takes no load and leaves the rail to the other patch,
  // continuously and about linearly in the weight.
  const double h = c.hertz_compliance_m_per_N;
  const double cl = c.rail_lateral_compliance_m_per_N, cv = c.rail_vertical_compliance_m_per_N;
  const std::uint32_t present = w.found.present;
  const std::array<double, 2>& weight = w.found.weight;
  const ContactPatch& p0 = w.found.patch[0];
  const ContactPatch& p1 = w.found.patch[1];
  const std::array<double, 2> approach{weight[0] * a_in[0], weight[1] * a_in[1]};
  const auto& a = approach;
  bool on0 = (present & 1u) != 0 && a[0] > 0.0;
  bool on1 = (present & 2u) != 0 && a[1] > 0.0;
  const double m00 = h + p0.sin_angle * p0.sin_angle * cl + p0.cos_angle * p0.cos_angle * cv;
  const double m11 = h + p1.sin_angle * p1.sin_angle * cl + p1.cos_angle * p1.cos_angle * cv;
  double n0 = 0.0, n1 = 0.0;
  if (on0 && on1) {
    const double m01 = p0.sin_angle * p1.sin_angle * cl + p0.cos_angle * p1.cos_angle * cv;
    const double det = m00 * m11 - m01 * m01;  // > 0: h > 0
    n0 = (m11 * a[0] - m01 * a[1]) / det;
    n1 = (m00 * a[1] - m01 * a[0]) / det;
    // At most one comes out negative (both would need det < 0): drop it, solve the other alone.
    if (n0 < 0.0)
      on0 = false;
    else if (n1 < 0.0)
      on1 = false;
  }
  if (on0 && !on1) n0 = a[0] / m00;
  if (on1 && !on0) n1 = a[1] / m11;
  const std::array<bool, 2> on{on0, on1};
  std::array<double, 2> n{n0, n1};
  w.loaded = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    if (!on[k]) {
      w.patch[k].normal_N = 0.0;
      continue;
    }
    // The track's dampers, in series along the patch normal.
    const ContactPatch& g = w.found.patch[k];
    const double cd = g.sin_angle * g.sin_angle * c.rail_vertical_damping_Ns_per_m +
                      g.cos_angle * g.cos_angle * c.rail_lateral_damping_Ns_per_m;
    const double damping = cd > 0.0 ? c.rail_lateral_damping_Ns_per_m * c.rail_vertical_damping_Ns_per_m / cd : 0.0;
    n[k] += weight[k] * damping * a_rate[k];
    if (n[k] > 0.0) {
      w.patch[k].normal_N = n[k];
      w.loaded |= 1u << k;
    } else {
      w.patch[k].normal_N = 0.0;
    }
  }
}

// One wheel's patches at its shift, their levers and approaches, into `w`.
void wheel_approach(const ProfileContactParams& c, int side, const WheelsetMotion& m, const TrackPoint& rail,
                    Wheel& w) {
  const double s = side_sign(side);
  const unsigned u = static_cast<unsigned>(side);
  const double y_s = m.y_m - rail.rail_lateral_m[u];
  const double y_s_rate = m.y_mps - rail.rail_lateral_rate_mps[u];
  // The contact region lies about r0 below the axle: the roll moves it sideways (contact_geometry.hpp).
  const double r0 = c.geometry->params.nominal_radius_m;
  WheelPatches& found = w.found;
  lookup_wheel_patches(*c.geometry, side, y_s + r0 * m.roll_rad, y_s, found);
  const double position_rate = y_s_rate + r0 * m.roll_radps;
  std::array<double, 2>& a = w.approach_m;
  std::array<double, 2>& a_rate = w.approach_rate_mps;
  a = {};
  a_rate = {};
  for (std::size_t k = 0; k < 2; ++k) {
    if (((found.present >> k) & 1u) == 0) continue;
    Patch& p = w.patch[k];
    const ContactPatch& g = found.patch[k];
    p.lever_m = s * g.lateral_m - found.table_shift_m;
    const double e =
        c.static_interference_m[u] + rail.rail_vertical_m[u] - m.z_m - m.roll_rad * p.lever_m + g.rigid_height_m;
    a[k] = e * g.cos_angle;
    if (!(a[k] > 0.0)) continue;  // not pressed in: no force, no rate needed
    // The rigid height rises with the position at s tan(delta): the rail's slope under the point.
    const double e_rate = rail.rail_vertical_rate_mps[u] - m.z_mps - m.roll_radps * p.lever_m +
                          s * g.sin_angle / g.cos_angle * position_rate;
    a_rate[k] = e_rate * g.cos_angle;
  }
}

// One wheel's patches at its shift, their levers and normal forces, into `w`.
void wheel_normal(const ProfileContactParams& c, int side, const WheelsetMotion& m, const TrackPoint& rail, Wheel& w) {
  wheel_approach(c, side, m, rail, w);
  normal_forces(c, w.approach_m, w.approach_rate_mps, w);
}

// Q of one wheel at rest, centred, for a trial static interference.
double static_wheel_load(ProfileContactParams c, int side, double interference_m) {
  c.static_interference_m[static_cast<unsigned>(side)] = interference_m;
  Wheel w;
  wheel_normal(c, side, WheelsetMotion{}, TrackPoint{}, w);
  double q = 0.0;
  for (std::size_t k = 0; k < 2; ++k) q += w.patch[k].normal_N * w.found.patch[k].cos_angle;
  return q;
}

}  // namespace

ProfileContactParams ProfileContactParams::from(const VehicleParams& p, double q0, const ContactGeometry& g) {
  ProfileContactParams c;
  c.geometry = &g;
  c.kalker = KalkerTable(p.poisson_ratio);
  const double e_star = contact_modulus_Pa(p.youngs_modulus_Pa, p.poisson_ratio);
  c.inverse_contact_modulus_per_Pa = 1.0 / e_star;
  c.shear_modulus_Pa = p.youngs_modulus_Pa / (2.0 * (1.0 + p.poisson_ratio));
  c.rail_vertical_compliance_m_per_N = 1.0 / p.rail_vertical_stiffness_N_per_m;
  c.rail_lateral_compliance_m_per_N = 1.0 / p.flange_stiffness_N_per_m;
  c.rail_vertical_damping_Ns_per_m = p.rail_vertical_damping_Ns_per_m;
  c.rail_lateral_damping_Ns_per_m = p.flange_damping_Ns_per_m;
  c.friction_coefficient = p.friction_coefficient;
  c.creep_reference_speed_mps = p.creep_reference_speed_mps;
  c.creep_law = p.creep_law;

  // The centred row's touching patches: the spin's fallback radius and the Hertz layer's
  // stiffness, Hertz's 3 N / (2 delta) at the static load there.
  const WheelPatches left = lookup_wheel_patches(g, 0, 0.0, 0.0);
  const WheelPatches right = lookup_wheel_patches(g, 1, 0.0, 0.0);
  // The touching patch of a wheel is its highest one (gap 0; the other lies lower by its gap).
  const auto highest = [](const WheelPatches& w) {
    const ContactPatch* best = w.patch.data();
    bool any = false;
    for (std::size_t k = 0; k < 2; ++k) {
      if (((w.present >> k) & 1u) == 0) continue;
      if (!any || w.patch[k].rigid_height_m > best->rigid_height_m) best = &w.patch[k];
      any = true;
    }
    return best;
  };
  const ContactPatch* touching = highest(left);
  const ContactPatch* touching_right = highest(right);
  c.centre_rolling_radius_m = 0.5 * (touching->rolling_radius_m + touching_right->rolling_radius_m);
  const double n0 = q0 / touching->cos_angle;
  const double n3 = deterministic_cbrt(n0 * c.inverse_contact_modulus_per_Pa);
  const double approach = g.centre_approach_scale * n3 * n3;
  c.hertz_compliance_m_per_N = approach / (1.5 * n0);

  // The static interference of each wheel: Q = Q0 at rest, centred (bisection; construction only).
  for (int side = 0; side < kSides; ++side) {
    double lo = 0.0, hi = 0.01;
    for (int i = 0; i < 200 && lo < hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      if (static_wheel_load(c, side, mid) < q0)
        lo = mid;
      else
        hi = mid;
    }
    c.static_interference_m[static_cast<unsigned>(side)] = 0.5 * (lo + hi);
  }
  // The forces at rest, centred, by the very arithmetic of the tick: F_z is measured from them.
  const WheelsetContact rest = profile_wheelset_contact(c, WheelsetMotion{}, TrackPoint{}, 0.0, 0.0);
  c.static_vertical_force_N = rest.force_z_N;
  return c;
}

namespace {

struct Creep {
  double fx, ft, mn;
};

// One wheelset's contact between the phases below. Not value-initialised: each phase sets what the
// next reads (the creep forces for the loaded patches only, read only there).
// NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): see above
struct WheelsetScratch {
  std::array<Wheel, kSides> wheels;
  std::array<std::array<Creep, 2>, kSides> creep;
  double yaw_rate_abs;  // the wheelset's yaw rate with the track's own added
  double spin;
};

// Hertz and Kalker at each loaded patch; the spin at which the longitudinal creep torques balance.
// Summed per wheel, then the two wheels: mirror-image wheels give the same sums to the bit.
void patches_and_spin(const ProfileContactParams& c, double V, WheelsetScratch& ws) {
  std::array<double, kSides> torque_num{}, torque_den{};
  for (std::size_t side = 0; side < 2; ++side) {
    Wheel& w = ws.wheels[side];
    for (std::size_t k = 0; k < 2; ++k) {
      if (((w.loaded >> k) & 1u) == 0) continue;
      Patch& p = w.patch[k];
      const ContactPatch& g = w.found.patch[k];
      p.sqrt_ab_m = g.hertz_scale * deterministic_cbrt_fast(p.normal_N * c.inverse_contact_modulus_per_Pa);
      p.ab_m2 = p.sqrt_ab_m * p.sqrt_ab_m;
      p.kalker = c.kalker.at_row(g.kalker_row);
      const double f11r = c.shear_modulus_Pa * p.ab_m2 * p.kalker.c11 * g.rolling_radius_m;
      torque_num[side] += f11r * (V - ws.yaw_rate_abs * p.lever_m);
      torque_den[side] += f11r * g.rolling_radius_m;
    }
  }
  const double num = torque_num[0] + torque_num[1], den = torque_den[0] + torque_den[1];
  ws.spin = den > 0.0 ? num / den : V / c.centre_rolling_radius_m;
}

// Kalker's linear creep forces of every loaded patch.
void creep_forces(const ProfileContactParams& c, const WheelsetMotion& m, const TrackPoint& rail, double V,
                  WheelsetScratch& ws) {
  const double per_v_ref = 1.0 / (V > c.creep_reference_speed_mps ? V : c.creep_reference_speed_mps);
  const double G = c.shear_modulus_Pa;
  for (std::size_t side = 0; side < 2; ++side) {
    const double s = side_sign(static_cast<int>(side));
    const Wheel& w = ws.wheels[side];
    const double y_s_rate = m.y_mps - rail.rail_lateral_rate_mps[side];
    for (std::size_t k = 0; k < 2; ++k) {
      if (((w.loaded >> k) & 1u) == 0) continue;
      const Patch& p = w.patch[k];
      const ContactPatch& g = w.found.patch[k];
      const double r = g.rolling_radius_m;
      const double sn = g.sin_angle, cs = g.cos_angle;
      const double slip_y = y_s_rate + r * m.roll_radps - V * m.yaw_rad;
      const double slip_z = m.z_mps + m.roll_radps * p.lever_m - rail.rail_vertical_rate_mps[side];
      const double xi_x = (V - ws.yaw_rate_abs * p.lever_m - ws.spin * r) * per_v_ref;
      const double xi_t = (slip_y * cs + s * slip_z * sn) * per_v_ref;
      const double xi_sp = (ws.yaw_rate_abs * cs - s * ws.spin * sn) * per_v_ref;
      const double f11 = G * p.ab_m2 * p.kalker.c11;
      const double f22 = G * p.ab_m2 * p.kalker.c22;
      const double f23 = G * p.ab_m2 * p.sqrt_ab_m * p.kalker.c23;
      const double f33 = G * p.ab_m2 * p.ab_m2 * p.kalker.c33;
      ws.creep[side][k] = {-f11 * xi_x, -f22 * xi_t - f23 * xi_sp, f23 * xi_t - f33 * xi_sp};
    }
  }
}

// The heuristic saturation of every loaded patch's creep forces.
void saturate(const ProfileContactParams& c, WheelsetScratch& ws) {
  for (std::size_t side = 0; side < 2; ++side) {
    for (std::size_t k = 0; k < 2; ++k) {
      if (((ws.wheels[side].loaded >> k) & 1u) == 0) continue;
      Creep& f = ws.creep[side][k];
      const double normal_N = ws.wheels[side].patch[k].normal_N;
      const double beta = std::sqrt(f.fx * f.fx + f.ft * f.ft) / (c.friction_coefficient * normal_N);
      const double alpha = heuristic_saturation(beta);
      f.fx *= alpha;
      f.ft *= alpha;
      f.mn *= alpha;
    }
  }
}

// The forces on the wheelset and on each wheel, from the patches' normal and creep forces.
void wheelset_forces(const ProfileContactParams& c, const WheelsetScratch& ws, WheelsetContact& out) {
  // Not value-initialised: the sums start at zero here, every wheel's fields are set below.
  out.force_y_N = 0.0;
  out.force_z_N = 0.0;
  out.moment_x_Nm = 0.0;
  out.moment_z_Nm = 0.0;
  out.beyond_table = false;
  for (int side = 0; side < kSides; ++side) {
    const double s = side_sign(side);
    const unsigned u = static_cast<unsigned>(side);
    const Wheel& w = ws.wheels[u];
    WheelRailForces& f = out.wheel[u];
    out.beyond_table = out.beyond_table || w.found.beyond_table;
    // Summed per wheel first, then the two wheels: mirror-image wheels then cancel exactly.
    double lateral = 0.0, vertical = 0.0, fx_sum = 0.0, moment_x = 0.0, moment_z = 0.0;
    double steepest_sin = 0.0, steepest_cos = 1.0;
    for (std::size_t k = 0; k < 2; ++k) {
      if (((w.loaded >> k) & 1u) == 0) continue;
      const Patch& p = w.patch[k];
      const ContactPatch& g = w.found.patch[k];
      const Creep& cf = ws.creep[u][k];
      const double r = g.rolling_radius_m;
      const double sn = g.sin_angle, cs = g.cos_angle;
      const double lat = cf.ft * cs - s * p.normal_N * sn;
      const double vert = s * cf.ft * sn + p.normal_N * cs;
      lateral += lat;
      vertical += vert;
      fx_sum += cf.fx;
      moment_x += p.lever_m * vert + r * lat;
      moment_z += -p.lever_m * cf.fx + cf.mn * cs;
      if (sn > steepest_sin) {
        steepest_sin = sn;
        steepest_cos = cs;
      }
    }
    out.force_y_N += lateral;
    out.force_z_N += vertical;
    out.moment_x_Nm += moment_x;
    out.moment_z_Nm += moment_z;
    f.lifted = w.loaded == 0 || !(vertical > 0.0);
    f.Q_N = f.lifted ? 0.0 : vertical;
    f.Y_N = -s * lateral;
    f.creep_x_N = fx_sum;
    f.contact_sin = steepest_sin;
    f.contact_cos = steepest_cos;
    f.flange_contact = steepest_sin >= kFlangeContactSin;
  }
  out.force_z_N -= c.static_vertical_force_N;
}

// Each phase for every one of the N wheelsets before the next phase: the wheelsets' chains of
// square roots and divisions are independent and overlap. Per wheelset the same operations in the
// same order as one wheelset alone: the same bits.
template <int N>
void wheelset_contacts(const ProfileContactParams& c, const WheelsetMotion* motion, const TrackPoint* rail, double V,
                       const double* curvature_per_m, WheelsetContact* out) {
  std::array<WheelsetScratch, N> scratch;
  for (int i = 0; i < N; ++i) {
    WheelsetScratch& ws = scratch[static_cast<unsigned>(i)];
    ws.yaw_rate_abs = motion[i].yaw_radps + V * curvature_per_m[i];  // the track's own yaw rate added
    wheel_approach(c, 0, motion[i], rail[i], ws.wheels[0]);
    wheel_approach(c, 1, motion[i], rail[i], ws.wheels[1]);
  }
  for (WheelsetScratch& ws : scratch) {
    for (Wheel& w : ws.wheels) normal_forces(c, w.approach_m, w.approach_rate_mps, w);
  }
  for (WheelsetScratch& ws : scratch) patches_and_spin(c, V, ws);
  for (int i = 0; i < N; ++i) creep_forces(c, motion[i], rail[i], V, scratch[static_cast<unsigned>(i)]);
  if (c.creep_law == CreepLaw::heuristic) {
    for (WheelsetScratch& ws : scratch) saturate(c, ws);
  }
  for (int i = 0; i < N; ++i) wheelset_forces(c, scratch[static_cast<unsigned>(i)], out[i]);
}

}  // namespace

void profile_wheelset_contacts(const ProfileContactParams& c, int count, const WheelsetMotion* motion,
                               const TrackPoint* rail, double speed_mps, const double* curvature_per_m,
                               WheelsetContact* out) {
  if (count == kWheelsets) {
    wheelset_contacts<kWheelsets>(c, motion, rail, speed_mps, curvature_per_m, out);
    return;
  }
  for (int i = 0; i < count && i < kWheelsets; ++i)
    wheelset_contacts<1>(c, motion + i, rail + i, speed_mps, curvature_per_m + i, out + i);
}

WheelsetContact profile_wheelset_contact(const ProfileContactParams& c, const WheelsetMotion& m, const TrackPoint& rail,
                                         double speed_mps, double curvature_per_m) {
  WheelsetContact out;  // NOLINT(cppcoreguidelines-pro-type-member-init): the call sets all of it
  profile_wheelset_contacts(c, 1, &m, &rail, speed_mps, &curvature_per_m, &out);
  return out;
}

ProfileWheelsetDetail profile_wheelset_contact_detail(const ProfileContactParams& c, const WheelsetMotion& m,
                                                      const TrackPoint& rail, double speed_mps,
                                                      double curvature_per_m) {
  // The phases of wheelset_contacts<1>, one after the other, keeping the scratch.
  const double V = speed_mps;
  WheelsetScratch ws;
  ws.yaw_rate_abs = m.yaw_radps + V * curvature_per_m;
  wheel_approach(c, 0, m, rail, ws.wheels[0]);
  wheel_approach(c, 1, m, rail, ws.wheels[1]);
  for (Wheel& w : ws.wheels) normal_forces(c, w.approach_m, w.approach_rate_mps, w);
  patches_and_spin(c, V, ws);
  creep_forces(c, m, rail, V, ws);
  if (c.creep_law == CreepLaw::heuristic) saturate(c, ws);
  ProfileWheelsetDetail d;
  wheelset_forces(c, ws, d.contact);
  d.spin_radps = ws.spin;
  const double v_ref = V > c.creep_reference_speed_mps ? V : c.creep_reference_speed_mps;
  d.reference_speed_mps = v_ref;
  for (std::size_t side = 0; side < 2; ++side) {
    const double s = side_sign(static_cast<int>(side));
    const Wheel& w = ws.wheels[side];
    ProfileWheelDetail& out = d.wheel[side];
    out.table_shift_m = w.found.table_shift_m;
    const double y_s_rate = m.y_mps - rail.rail_lateral_rate_mps[side];
    for (std::size_t k = 0; k < 2; ++k) {
      ProfilePatchDetail& p = out.patch[k];
      p.present = ((w.found.present >> k) & 1u) != 0;
      if (!p.present) continue;
      const ContactPatch& g = w.found.patch[k];
      p.weight = w.found.weight[k];
      p.lateral_m = g.lateral_m;
      p.lever_m = w.patch[k].lever_m;
      p.rolling_radius_m = g.rolling_radius_m;
      p.sin_angle = g.sin_angle;
      p.cos_angle = g.cos_angle;
      p.approach_m = w.approach_m[k];
      p.loaded = ((w.loaded >> k) & 1u) != 0;
      p.normal_N = w.patch[k].normal_N;
      // The row coordinate back to a/b (kalker_table.hpp: a/b = 0.1 (u + 1) up to 1, then b/a = 0.1 (19 - u)).
      const double u = g.kalker_row;
      p.a_over_b = u <= 9.0 ? 0.1 * (u + 1.0) : 1.0 / (0.1 * (19.0 - u));
      if (!p.loaded) continue;
      p.sqrt_ab_m = w.patch[k].sqrt_ab_m;
      p.kalker = w.patch[k].kalker;
      // The creepages as creep_forces forms them.
      const double r = g.rolling_radius_m;
      const double slip_y = y_s_rate + r * m.roll_radps - V * m.yaw_rad;
      const double slip_z = m.z_mps + m.roll_radps * p.lever_m - rail.rail_vertical_rate_mps[side];
      p.creepage_x = (V - ws.yaw_rate_abs * p.lever_m - ws.spin * r) / v_ref;
      p.creepage_t = (slip_y * g.cos_angle + s * slip_z * g.sin_angle) / v_ref;
      p.creepage_spin_per_m = (ws.yaw_rate_abs * g.cos_angle - s * ws.spin * g.sin_angle) / v_ref;
      p.fx_N = ws.creep[side][k].fx;
      p.ft_N = ws.creep[side][k].ft;
      p.mn_Nm = ws.creep[side][k].mn;
    }
  }
  return d;
}

}  // namespace derail::model
