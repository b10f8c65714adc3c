#pragma once
// The equations of motion: state -> state derivative, for one frozen track frame.
//
// Each body is seen in the track-following frame at its own position s along the track. Between a
// parent and a child body ds apart, the child's frame is yawed by ds*kappa, offset laterally by the
// versine kappa*ds^2/2 and rolled by the change of track roll (twist), with kappa the mean curvature
// of the two frames; every suspension deflection sees those terms, so a vehicle standing on its own
// radii still loads its suspension as a real one does (docs/physics.md, "Deflection of a spring-damper"),
// and every damper sees their rate where the curvature and cant change (a transition). Forces act
// at the attachment points (small rotations, moment = r x F); the static vertical preloads of the
// springs stay vertical when a body rotates, which gives the gravitational (destabilising) roll and
// pitch terms, and the body below carries the preload where the body above's attachment now is:
// a body's weight moving sideways (a lateral deflection, the versine on a curve) loads its support
// off-centre, as a wheelset's rail loads do (the contact's -y Q roll moment).
// Pseudo-forces per body of mass m: lateral m(-V^2 kappa cos c + g sin c), vertical
// m(g(1 - cos c) - V^2 kappa sin c), c the signed cant angle (track_input.hpp).
// Spinning wheelsets (H = I_spin V/r0 along +y): roll gains +H(psi' + V kappa), yaw gains -H phi'.
#include <array>

#include "derail/model/profile_contact.hpp"
#include "derail/model/suspension_topology.hpp"
#include "derail/model/tick_output.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/model/vehicle_state.hpp"
#include "derail/model/wheel_rail_contact.hpp"

namespace derail::model {

// The track as every body sees it during one tick (computed once per tick, trigonometry included).
struct TrackFrame {
  double speed_mps = 0.0;
  std::array<double, kBodies> curvature_per_m{};
  std::array<double, kBodies> cant_rad{};
  std::array<double, kBodies> sin_cant{};
  std::array<double, kBodies> cos_cant{};
  std::array<double, kBodies> curvature_rate_per_m_s{};
  std::array<double, kBodies> cant_rate_radps{};
  std::array<TrackPoint, kWheelsets> rail{};  // irregularities at the start of the tick, and rates

  static TrackFrame from(const TrackInput& in);
};

// What the derivative takes from the track frame alone, with no state in it: every spring-damper's
// curve deflection and its rate, the bogie centres' frame offsets, the curving pseudo-forces.
// Computed once a tick (VehicleDynamics::tick_terms) instead of in each of the tick's
// derivatives; the same operations on the same values, so the same bits.
struct TickTerms {
  const TrackFrame* frame = nullptr;
  std::array<Vec3, SuspensionTopology::kPrimary + SuspensionTopology::kSecondary> spring_deflection_m{};
  std::array<Vec3, SuspensionTopology::kPrimary + SuspensionTopology::kSecondary> spring_deflection_rate_mps{};
  std::array<double, 2> centre_lateral_m{};  // the bogie centre's lateral curve deflection
  std::array<double, 2> centre_roll_rad{};   // and its frame offsets (twist, yaw)
  std::array<double, 2> centre_yaw_rad{};
  std::array<double, kBodies> pseudo_fy_N{};  // the curving pseudo-forces of each body
  std::array<double, kBodies> pseudo_fz_N{};
};

class VehicleDynamics {
 public:
  // With profile contact the vehicle needs the table named by params.contact_table_hash:
  // `contact_table` (one the host loaded and keeps for the vehicle's life) or, if null, the
  // built-in one of that hash (builtin_contact_lookup.hpp). If neither has that hash,
  // contact_ready() is false and the vehicle does not step.
  explicit VehicleDynamics(const VehicleParams& params, const ContactGeometry* contact_table = nullptr);

  // xdot = f(x) with the track frame frozen and rail irregularities advanced by tau_s from the
  // start of the tick. If `contact` is given, it receives the per-wheel forces at x.
  void derivative(const TrackFrame& track, double tau_s, const StateVector& x, StateVector& xdot,
                  TickOutput* contact = nullptr) const;
  // The same with the frame's terms computed once (tick_terms(track)): the same bits.
  void derivative(const TickTerms& terms, double tau_s, const StateVector& x, StateVector& xdot,
                  TickOutput* contact = nullptr) const;
  // The terms of `track` for derivative(); they refer to `track`, which must outlive them.
  TickTerms tick_terms(const TrackFrame& track) const;

  const VehicleParams& params() const { return params_; }
  const SuspensionTopology& topology() const { return topology_; }
  const ContactParams& contact_params() const { return contact_; }
  const ProfileContactParams& profile_contact_params() const { return profile_; }
  ContactModel contact_model() const { return params_.contact_model; }
  bool contact_ready() const { return params_.contact_model == ContactModel::conical || profile_.geometry != nullptr; }
  double static_wheel_load_N() const { return contact_.static_wheel_load_N; }
  double total_mass_kg() const { return total_mass_kg_; }

 private:
  VehicleParams params_;
  SuspensionTopology topology_;
  ContactParams contact_;
  ProfileContactParams profile_;
  double total_mass_kg_;
  std::array<double, kBodies> mass_kg_{};
  std::array<std::array<double, 3>, kBodies> inertia_kgm2_{};  // roll, pitch, yaw
};

}  // namespace derail::model
