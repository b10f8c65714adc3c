#pragma once
// Which body connects to which, where, and with what: built once from a parameter set.
// Chrono-style: the topology (attachment points, lever arms, distances along the track) is derived
// from the geometry fields; left and right are one loop over the side sign, never two copies.
#include <array>

#include "derail/model/vehicle_params.hpp"
#include "derail/model/vehicle_state.hpp"

namespace derail::model {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// A linear spring-damper in x, y and z between a point of a parent body and a point of a child body.
// The parent is always the body above (carbody over bogie, bogie over wheelset): the static preload
// pushes the parent up and the child down.
struct SpringDamperElement {
  int parent = 0;
  int child = 0;
  Vec3 r_parent;      // attachment point from the parent's CG, parent frame
  Vec3 r_child;       // attachment point from the child's CG, child frame
  double ds_m = 0.0;  // child's position along the track minus the parent's
  Vec3 stiffness_N_per_m;
  Vec3 damping_Ns_per_m;
  double preload_N = 0.0;  // static vertical force carried at equilibrium
};

// Carbody-to-bogie elements acting at the bogie centre: bump stop, anti-roll bar, yaw stiffness.
struct BogieCentreLink {
  int bogie = 0;
  Vec3 r_carbody;
  Vec3 r_bogie;
  double ds_m = 0.0;
};

struct SuspensionTopology {
  static constexpr int kPrimary = 8;    // one per axlebox
  static constexpr int kSecondary = 4;  // one per side per bogie
  // In mirrored pairs: springs[2k] is a left element (y > 0), springs[2k + 1] its right image.
  std::array<SpringDamperElement, kPrimary + kSecondary> springs{};
  std::array<BogieCentreLink, 2> bogie_centre{};
  std::array<double, kBodies> body_x_m{};       // position along the track from the carbody CG
  std::array<double, kBodies> body_height_m{};  // CG height above the rail plane

  static SuspensionTopology build(const VehicleParams& p);
};

// Lateral bump stop force for a lateral deflection (odd in the deflection, 0 inside the free gap).
double bump_stop_force_N(const BumpStop& stop, double deflection_m);

}  // namespace derail::model
