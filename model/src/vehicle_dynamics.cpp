#include "derail/model/vehicle_dynamics.hpp"

#include <cmath>

#include "derail/model/builtin_contact_lookup.hpp"
#include "derail/model/deterministic_math.hpp"
#include "derail/model/physical_constants.hpp"

namespace derail::model {
namespace {

// Small-motion pose of a body in its own track frame (wheelsets: pitch 0).
struct Pose {
  double y, z, roll, pitch, yaw;
};

// Generalised force on a body: lateral, vertical, and moments about x, y, z. No member
// initialisers: the per-call scratch wrenches are set, not zeroed; `Wrench{}` is zero.
struct Wrench {
  double fy, fz, mx, my, mz;
};

Pose pose_of(const StateVector& x, int body, int base) {
  const int o = base + body_offset(body);
  if (has_pitch(body)) return {x[o], x[o + 1], x[o + 2], x[o + 3], x[o + 4]};
  return {x[o], x[o + 1], x[o + 2], 0.0, x[o + 3]};
}

// Rotational part of a point's displacement: omega x r.
Vec3 rotation_of(const Pose& p, const Vec3& r) {
  return {p.pitch * r.z - p.yaw * r.y, p.yaw * r.x - p.roll * r.z, p.roll * r.y - p.pitch * r.x};
}

// Displacement of the body point r (body frame): translation plus omega x r (no x translation DOF).
Vec3 displacement_of(const Pose& p, const Vec3& r) {
  const Vec3 rot = rotation_of(p, r);
  return {rot.x, p.y + rot.y, p.z + rot.z};
}

void add_force(Wrench& w, const Vec3& r, const Vec3& f) {
  w.fy += f.y;
  w.fz += f.z;
  w.mx += r.y * f.z - r.z * f.y;
  w.my += r.z * f.x - r.x * f.z;
  w.mz += r.x * f.y - r.y * f.x;
}

// w = 0 + the force f at r: what add_force gives on a zero wrench, to the bit (0.0 + v keeps the
// sum's signed zero), without zeroing the wrench first.
void set_force(Wrench& w, const Vec3& r, const Vec3& f) {
  w.fy = 0.0 + f.y;
  w.fz = 0.0 + f.z;
  w.mx = 0.0 + (r.y * f.z - r.z * f.y);
  w.my = 0.0 + (r.z * f.x - r.x * f.z);
  w.mz = 0.0 + (r.x * f.y - r.y * f.x);
}

// w += a + b, component by component (a + b == b + a: a mirrored pair sums alike either way).
void add_pair(Wrench& w, const Wrench& a, const Wrench& b) {
  w.fy += a.fy + b.fy;
  w.fz += a.fz + b.fz;
  w.mx += a.mx + b.mx;
  w.my += a.my + b.my;
  w.mz += a.mz + b.mz;
}

// Moment change of a vertical force F (up > 0) fixed in direction, at r on a rotated body.
void add_preload_moment(Wrench& w, const Pose& p, const Vec3& r, double force_up_N) {
  const Vec3 rot = rotation_of(p, r);
  w.mx += force_up_N * rot.y;
  w.my -= force_up_N * rot.x;
}

// Frame change from a parent's track frame to a child's ds further on: deflection terms at the
// child's point r (height h of the child's CG above the rail).
struct FrameOffset {
  double yaw_rad;    // kappa ds
  double lateral_m;  // kappa ds^2 / 2
  double roll_rad;   // child's track roll minus parent's (track roll = -cant)
};

FrameOffset frame_offset(const TrackFrame& t, int parent, int child, double ds) {
  const double kappa =
      0.5 * (t.curvature_per_m[static_cast<unsigned>(parent)] + t.curvature_per_m[static_cast<unsigned>(child)]);
  return {kappa * ds, 0.5 * kappa * ds * ds,
          -(t.cant_rad[static_cast<unsigned>(child)] - t.cant_rad[static_cast<unsigned>(parent)])};
}

// The same offsets' rates of change: they are linear in curvature and cant.
FrameOffset frame_offset_rate(const TrackFrame& t, int parent, int child, double ds) {
  const double kappa_rate = 0.5 * (t.curvature_rate_per_m_s[static_cast<unsigned>(parent)] +
                                   t.curvature_rate_per_m_s[static_cast<unsigned>(child)]);
  return {kappa_rate * ds, 0.5 * kappa_rate * ds * ds,
          -(t.cant_rate_radps[static_cast<unsigned>(child)] - t.cant_rate_radps[static_cast<unsigned>(parent)])};
}

Vec3 curve_deflection(const FrameOffset& f, const Vec3& r_child, double child_height_m) {
  return {-f.yaw_rad * r_child.y, f.lateral_m + f.yaw_rad * r_child.x - f.roll_rad * (child_height_m + r_child.z),
          f.roll_rad * r_child.y};
}

}  // namespace

TrackFrame TrackFrame::from(const TrackInput& in) {
  TrackFrame t;
  t.speed_mps = in.speed_mps;
  for (int i = 0; i < kWheelsets; ++i) {
    const auto& p = in.at[static_cast<unsigned>(i)];
    const unsigned b = static_cast<unsigned>(wheelset_body(i));
    t.curvature_per_m[b] = p.curvature_per_m;
    t.cant_rad[b] = p.cant_rad;
    t.curvature_rate_per_m_s[b] = p.curvature_rate_per_m_s;
    t.cant_rate_radps[b] = p.cant_rate_radps;
    t.rail[static_cast<unsigned>(i)] = p;
  }
  // A bogie follows the mean of its wheelsets, the carbody the mean of its bogies.
  const auto mean = [](std::array<double, kBodies>& v, unsigned to, unsigned a, unsigned b) {
    v[to] = 0.5 * (v[a] + v[b]);
  };
  for (int j = 0; j < 2; ++j) {
    const unsigned b = static_cast<unsigned>(bogie_body(j)), w0 = static_cast<unsigned>(wheelset_body(2 * j));
    for (auto* v : {&t.curvature_per_m, &t.cant_rad, &t.curvature_rate_per_m_s, &t.cant_rate_radps})
      mean(*v, b, w0, w0 + 1);
  }
  for (auto* v : {&t.curvature_per_m, &t.cant_rad, &t.curvature_rate_per_m_s, &t.cant_rate_radps}) mean(*v, 0, 1, 2);
  for (unsigned b = 0; b < static_cast<unsigned>(kBodies); ++b) {
    t.sin_cant[b] = deterministic_sin(t.cant_rad[b]);  // the same bits on every target
    t.cos_cant[b] = deterministic_cos(t.cant_rad[b]);
  }
  return t;
}

// NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): contact_ is set below, from the parameters
VehicleDynamics::VehicleDynamics(const VehicleParams& params, const ContactGeometry* contact_table)
    : params_(params), topology_(SuspensionTopology::build(params)) {
  const VehicleParams& p = params_;
  mass_kg_ = {p.carbody_mass_kg,  p.bogie_mass_kg,    p.bogie_mass_kg,   p.wheelset_mass_kg,
              p.wheelset_mass_kg, p.wheelset_mass_kg, p.wheelset_mass_kg};
  const std::array<double, 3> car{p.carbody_roll_inertia_kgm2, p.carbody_pitch_inertia_kgm2,
                                  p.carbody_yaw_inertia_kgm2};
  const std::array<double, 3> bogie{p.bogie_roll_inertia_kgm2, p.bogie_pitch_inertia_kgm2, p.bogie_yaw_inertia_kgm2};
  const std::array<double, 3> ws{p.wheelset_roll_inertia_kgm2, 0.0, p.wheelset_yaw_inertia_kgm2};
  inertia_kgm2_ = {car, bogie, bogie, ws, ws, ws, ws};
  total_mass_kg_ = p.carbody_mass_kg + 2.0 * p.bogie_mass_kg + 4.0 * p.wheelset_mass_kg;
  contact_ = ContactParams::from(p, total_mass_kg_ * kGravity_mps2 / kWheels);
  if (p.contact_model == ContactModel::profile) {
    const ContactGeometry* g =
        contact_table != nullptr ? contact_table : find_builtin_contact_geometry(p.contact_table_hash);
    if (g != nullptr && g->table_hash == p.contact_table_hash)
      profile_ = ProfileContactParams::from(p, contact_.static_wheel_load_N, *g);
  }
}

TickTerms VehicleDynamics::tick_terms(const TrackFrame& track) const {
  TickTerms t;
  t.frame = &track;
  const double V = track.speed_mps;
  const double V2 = V * V;
  // Curving pseudo-forces in each body's track plane (0.0 + : what they add to a zero wrench, to
  // the bit).
  for (unsigned b = 0; b < static_cast<unsigned>(kBodies); ++b) {
    const double m = mass_kg_[b];
    const double k = track.curvature_per_m[b];
    t.pseudo_fy_N[b] = 0.0 + m * (-V2 * k * track.cos_cant[b] + kGravity_mps2 * track.sin_cant[b]);
    t.pseudo_fz_N[b] = 0.0 + m * (kGravity_mps2 * (1.0 - track.cos_cant[b]) - V2 * k * track.sin_cant[b]);
  }
  for (std::size_t i = 0; i < topology_.springs.size(); ++i) {
    const SpringDamperElement& e = topology_.springs[i];
    const double height = topology_.body_height_m[static_cast<unsigned>(e.child)];
    t.spring_deflection_m[i] = curve_deflection(frame_offset(track, e.parent, e.child, e.ds_m), e.r_child, height);
    t.spring_deflection_rate_mps[i] =
        curve_deflection(frame_offset_rate(track, e.parent, e.child, e.ds_m), e.r_child, height);
  }
  for (std::size_t j = 0; j < topology_.bogie_centre.size(); ++j) {
    const BogieCentreLink& c = topology_.bogie_centre[j];
    const FrameOffset off = frame_offset(track, 0, c.bogie, c.ds_m);
    t.centre_lateral_m[j] = curve_deflection(off, c.r_bogie, topology_.body_height_m[static_cast<unsigned>(c.bogie)]).y;
    t.centre_roll_rad[j] = off.roll_rad;
    t.centre_yaw_rad[j] = off.yaw_rad;
  }
  return t;
}

void VehicleDynamics::derivative(const TrackFrame& track, double tau_s, const StateVector& x, StateVector& xdot,
                                 TickOutput* contact) const {
  derivative(tick_terms(track), tau_s, x, xdot, contact);
}

namespace {

// The steps of one derivative, in its order. Inlined: up to 33 derivatives a tick, where a call
// each cost 3-7 % of the tick; the same operations either way, so the same bits.
#define DERAIL_STEP __attribute__((always_inline)) inline

using Poses = std::array<Pose, kBodies>;
using Wrenches = std::array<Wrench, kBodies>;

// Every body's pose and its rate (all written: the caller does not value-initialise them).
DERAIL_STEP void poses_of(const StateVector& x, Poses& pos, Poses& vel) {
  for (int b = 0; b < kBodies; ++b) {
    pos[static_cast<unsigned>(b)] = pose_of(x, b, 0);
    vel[static_cast<unsigned>(b)] = pose_of(x, b, kDof);
  }
}

// Each body's wrench starts from its curving pseudo-forces.
DERAIL_STEP void start_from_pseudo_forces(const TickTerms& terms, Wrenches& w) {
  for (unsigned b = 0; b < static_cast<unsigned>(kBodies); ++b) {
    w[b] = {terms.pseudo_fy_N[b], terms.pseudo_fz_N[b], 0.0, 0.0, 0.0};
  }
}

// Sets `child` and `parent` to one spring-damper's contributions (they need no zeroing); `cd` and
// `cd_rate` are its curve deflection and rate (TickTerms).
DERAIL_STEP void spring_damper(const SpringDamperElement& e, const Vec3& cd, const Vec3& cd_rate, const Poses& pos,
                               const Poses& vel, Wrench& child, Wrench& parent) {
  const unsigned pa = static_cast<unsigned>(e.parent), ch = static_cast<unsigned>(e.child);
  const Vec3 up = displacement_of(pos[pa], e.r_parent);
  const Vec3 uc = displacement_of(pos[ch], e.r_child);
  const Vec3 vp = displacement_of(vel[pa], e.r_parent);
  const Vec3 vc = displacement_of(vel[ch], e.r_child);
  const Vec3 d{uc.x - up.x + cd.x, uc.y - up.y + cd.y, uc.z - up.z + cd.z};
  const Vec3 dv{vc.x - vp.x + cd_rate.x, vc.y - vp.y + cd_rate.y, vc.z - vp.z + cd_rate.z};
  const Vec3 f{-(e.stiffness_N_per_m.x * d.x + e.damping_Ns_per_m.x * dv.x),
               -(e.stiffness_N_per_m.y * d.y + e.damping_Ns_per_m.y * dv.y),
               -(e.stiffness_N_per_m.z * d.z + e.damping_Ns_per_m.z * dv.z)};
  set_force(child, e.r_child, f);
  set_force(parent, e.r_parent, {-f.x, -f.y, -f.z});
  add_preload_moment(parent, pos[pa], e.r_parent, e.preload_N);
  add_preload_moment(child, pos[ch], e.r_child, -e.preload_N);
  // The child carries the preload where the parent's attachment is, d away from its own: the
  // weight above moved sideways (or along) with the deflection, curve terms included.
  child.mx += e.preload_N * d.y;
  child.my -= e.preload_N * d.x;
}

// Primary and secondary spring-dampers, in mirrored pairs (left, right): each pair's two
// contributions are summed before they reach the bodies, so that a mirrored motion gives
// mirrored forces to the bit.
DERAIL_STEP void add_spring_dampers(const SuspensionTopology& topology, const TickTerms& terms, const Poses& pos,
                                    const Poses& vel, Wrenches& w) {
  for (std::size_t i = 0; i + 1 < topology.springs.size(); i += 2) {
    const SpringDamperElement& left = topology.springs[i];
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): set by spring_damper(), every tick
    Wrench child_l, parent_l, child_r, parent_r;
    spring_damper(left, terms.spring_deflection_m[i], terms.spring_deflection_rate_mps[i], pos, vel, child_l, parent_l);
    spring_damper(topology.springs[i + 1], terms.spring_deflection_m[i + 1], terms.spring_deflection_rate_mps[i + 1],
                  pos, vel, child_r, parent_r);
    add_pair(w[static_cast<unsigned>(left.child)], child_l, child_r);
    add_pair(w[static_cast<unsigned>(left.parent)], parent_l, parent_r);
  }
}

// Bogie centre: lateral bump stop, anti-roll bar, bogie yaw stiffness.
DERAIL_STEP void add_bogie_centres(const SuspensionTopology& topology, const VehicleParams& params,
                                   const TickTerms& terms, const Poses& pos, Wrenches& w) {
  for (std::size_t j = 0; j < topology.bogie_centre.size(); ++j) {
    const BogieCentreLink& c = topology.bogie_centre[j];
    const unsigned bg = static_cast<unsigned>(c.bogie);
    const Vec3 up = displacement_of(pos[0], c.r_carbody);
    const Vec3 uc = displacement_of(pos[bg], c.r_bogie);
    const double lateral = uc.y - up.y + terms.centre_lateral_m[j];
    const double f_bump = -bump_stop_force_N(params.lateral_bump_stop, lateral);
    add_force(w[bg], c.r_bogie, {0.0, f_bump, 0.0});
    add_force(w[0], c.r_carbody, {0.0, -f_bump, 0.0});

    const double roll = pos[bg].roll + terms.centre_roll_rad[j] - pos[0].roll;
    const double m_roll = -params.anti_roll_stiffness_Nm_per_rad * roll;
    w[bg].mx += m_roll;
    w[0].mx -= m_roll;
    const double yaw = pos[bg].yaw + terms.centre_yaw_rad[j] - pos[0].yaw;
    const double m_yaw = -params.secondary_yaw_stiffness_Nm_per_rad * yaw;
    w[bg].mz += m_yaw;
    w[0].mz -= m_yaw;
  }
}

// What the contact takes per wheelset: its motion, its rails (a copy of the frame's, advanced here
// by tau_s from the start of the tick) and its curvature.
DERAIL_STEP void wheelset_inputs(const TrackFrame& track, double tau_s, const Poses& pos, const Poses& vel,
                                 std::array<WheelsetMotion, kWheelsets>& motion,
                                 std::array<TrackPoint, kWheelsets>& rails, std::array<double, kWheelsets>& kappa) {
  for (int i = 0; i < kWheelsets; ++i) {
    const unsigned ui = static_cast<unsigned>(i);
    const unsigned b = static_cast<unsigned>(wheelset_body(i));
    const TrackPoint& r0 = track.rail[ui];
    TrackPoint& rail = rails[ui];
    for (unsigned s = 0; s < 2; ++s) {
      rail.rail_lateral_m[s] = r0.rail_lateral_m[s] + tau_s * r0.rail_lateral_rate_mps[s];
      rail.rail_vertical_m[s] = r0.rail_vertical_m[s] + tau_s * r0.rail_vertical_rate_mps[s];
    }
    motion[ui] = {pos[b].y, pos[b].z, pos[b].roll, pos[b].yaw, vel[b].y, vel[b].z, vel[b].roll, vel[b].yaw};
    kappa[ui] = track.curvature_per_m[b];
  }
}

// The contacts' forces and moments on the wheelsets, with the spinning wheelsets' gyroscopic
// couplings (spin momentum H = I_spin V / r0).
DERAIL_STEP void add_wheelset_wrenches(const std::array<WheelsetContact, kWheelsets>& wcs,
                                       const std::array<double, kWheelsets>& kappa, const Poses& vel,
                                       double spin_momentum, double V, Wrenches& w) {
  for (int i = 0; i < kWheelsets; ++i) {
    const unsigned ui = static_cast<unsigned>(i);
    const unsigned b = static_cast<unsigned>(wheelset_body(i));
    const WheelsetContact& wc = wcs[ui];
    w[b].fy += wc.force_y_N;
    w[b].fz += wc.force_z_N;
    w[b].mx += wc.moment_x_Nm + spin_momentum * (vel[b].yaw + V * kappa[ui]);
    w[b].mz += wc.moment_z_Nm - spin_momentum * vel[b].roll;
  }
}

// The per-wheel forces of the contacts, for the caller's outputs.
DERAIL_STEP void write_contact_forces(const std::array<WheelsetContact, kWheelsets>& wcs, TickOutput& contact) {
  for (int i = 0; i < kWheelsets; ++i) {
    const unsigned ui = static_cast<unsigned>(i);
    const WheelsetContact& wc = wcs[ui];
    for (int s = 0; s < kSides; ++s) {
      const WheelRailForces& c = wc.wheel[static_cast<unsigned>(s)];
      WheelOutput& o = contact.wheel[static_cast<unsigned>(wheel_index(i, s))];
      o.Y_N = c.Y_N;
      o.Q_N = c.Q_N;
      o.lifted = c.lifted;
      o.flange_contact = c.flange_contact;
      o.contact_angle_rad = c.lifted ? 0.0 : deterministic_atan(c.contact_sin / c.contact_cos);
    }
    contact.sum_y_N[ui] = wc.force_y_N;
    if (wc.beyond_table) contact.status = static_cast<StatusFlags>(contact.status | kStatusBeyondContactTable);
  }
}

// xdot: the velocities, and each body's wrench over its mass and inertias.
DERAIL_STEP void accelerations(const StateVector& x, const Wrenches& w, const std::array<double, kBodies>& mass_kg,
                               const std::array<std::array<double, 3>, kBodies>& inertia_kgm2, StateVector& xdot) {
  xdot.head<kDof>() = x.tail<kDof>();
  for (int b = 0; b < kBodies; ++b) {
    const unsigned ub = static_cast<unsigned>(b);
    const int o = kDof + body_offset(b);
    const Wrench& f = w[ub];
    xdot[o] = f.fy / mass_kg[ub];
    xdot[o + 1] = f.fz / mass_kg[ub];
    xdot[o + 2] = f.mx / inertia_kgm2[ub][0];
    if (has_pitch(b)) {
      xdot[o + 3] = f.my / inertia_kgm2[ub][1];
      xdot[o + 4] = f.mz / inertia_kgm2[ub][2];
    } else {
      xdot[o + 3] = f.mz / inertia_kgm2[ub][2];
    }
  }
}

#undef DERAIL_STEP

}  // namespace

void VehicleDynamics::derivative(const TickTerms& terms, double tau_s, const StateVector& x, StateVector& xdot,
                                 TickOutput* contact) const {
  const TrackFrame& track = *terms.frame;
  Poses pos;  // every pose written by poses_of: no value-initialisation (up to 33 calls a tick)
  Poses vel;
  poses_of(x, pos, vel);
  Wrenches w;
  start_from_pseudo_forces(terms, w);
  add_spring_dampers(topology_, terms, pos, vel, w);
  add_bogie_centres(topology_, params_, terms, pos, w);

  // Wheel-rail contact: the four wheelsets' contacts at once (the contact's phases overlap across
  // them).
  const double V = track.speed_mps;
  const double spin_momentum = params_.wheelset_spin_inertia_kgm2 * V / params_.wheel_radius_m;
  // The tick's scratch, set by the calls below before it is read (not value-initialised each tick).
  std::array<WheelsetMotion, kWheelsets> motion;          // NOLINT(cppcoreguidelines-pro-type-member-init): see above
  std::array<TrackPoint, kWheelsets> rails = track.rail;  // copied, not default-initialised first
  std::array<double, kWheelsets> kappa;                   // NOLINT(cppcoreguidelines-pro-type-member-init): see above
  std::array<WheelsetContact, kWheelsets> wcs;            // NOLINT(cppcoreguidelines-pro-type-member-init): see above
  wheelset_inputs(track, tau_s, pos, vel, motion, rails, kappa);
  if (params_.contact_model == ContactModel::profile) {
    profile_wheelset_contacts(profile_, kWheelsets, motion.data(), rails.data(), V, kappa.data(), wcs.data());
  } else {
    wheelset_contacts(contact_, kWheelsets, motion.data(), rails.data(), V, kappa.data(), wcs.data());
  }
  add_wheelset_wrenches(wcs, kappa, vel, spin_momentum, V, w);
  if (contact != nullptr) write_contact_forces(wcs, *contact);

  accelerations(x, w, mass_kg_, inertia_kgm2_, xdot);
}

}  // namespace derail::model
