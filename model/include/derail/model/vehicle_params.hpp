#pragma once
// The vehicle parameter set: a plain struct, SI units in every name. Topology (which body connects to
// which, at which point) lives in suspension_topology.hpp and is built from the geometry fields here.
#include <array>
#include <cstddef>
#include <cstdint>

namespace derail::model {

enum class ContactModel : std::uint8_t {
  conical,  // a cone on a knife-edge rail with a dead-band flange spring (wheel_rail_contact.hpp)
  profile,  // real wheel and rail profiles through a contact-geometry table (profile_contact.hpp)
};

// A wheel or rail profile's name as a contact-geometry table records it: NUL-padded ASCII.
inline constexpr std::size_t kProfileNameBytes = 24;
using ProfileName = std::array<char, kProfileNameBytes>;

enum class CreepLaw : std::uint8_t {
  linear,     // Kalker's linear theory, unsaturated
  heuristic,  // Kalker scaled by the Johnson-Vermeulen / Shen-Hedrick-Elkins saturation factor
};

// Non-linear lateral bump stop between carbody and bogie: free gap, then a force table in the
// deflection beyond it, linear between points and extrapolated with the last slope.
struct BumpStop {
  static constexpr int kMaxPoints = 8;
  double free_gap_m = 0.0;
  int points = 0;
  std::array<double, kMaxPoints> deflection_m{};  // total lateral deflection, > free_gap_m, increasing
  std::array<double, kMaxPoints> force_N{};
};

// No member initializers: the parameter sets start from `VehicleParams p{}` (all zero) and set
// every field; a holder that default-initialises one must value-initialise it (`{}`).
// NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): see above
struct VehicleParams {
  // Inertia
  double carbody_mass_kg;
  double carbody_roll_inertia_kgm2;
  double carbody_pitch_inertia_kgm2;
  double carbody_yaw_inertia_kgm2;
  double bogie_mass_kg;
  double bogie_roll_inertia_kgm2;
  double bogie_pitch_inertia_kgm2;
  double bogie_yaw_inertia_kgm2;
  double wheelset_mass_kg;
  double wheelset_roll_inertia_kgm2;
  double wheelset_spin_inertia_kgm2;  // polar inertia about the axle (gyroscopic terms)
  double wheelset_yaw_inertia_kgm2;

  // Primary suspension, per axlebox (8 of them)
  double primary_kx_N_per_m;
  double primary_ky_N_per_m;
  double primary_kz_N_per_m;
  double primary_cx_Ns_per_m;
  double primary_cy_Ns_per_m;
  double primary_cz_Ns_per_m;

  // Secondary suspension, per spring (one per side per bogie)
  double secondary_kx_N_per_m;
  double secondary_ky_N_per_m;
  double secondary_kz_N_per_m;
  double secondary_cx_Ns_per_m;
  double secondary_cy_Ns_per_m;
  double secondary_cz_Ns_per_m;
  double secondary_yaw_stiffness_Nm_per_rad;  // bogie rotational stiffness, per bogie
  double anti_roll_stiffness_Nm_per_rad;      // anti-roll bar, per bogie
  BumpStop lateral_bump_stop;                 // per bogie, at secondary height

  // Geometry
  double half_bogie_spacing_m;              // carbody CG to bogie centre, along x
  double half_wheelbase_m;                  // bogie centre to wheelset, along x
  double primary_lateral_semi_spacing_m;    // axlebox springs at y = +-this
  double secondary_lateral_semi_spacing_m;  // secondary springs at y = +-this
  double half_contact_spacing_m;            // wheel-rail contact points at y = +-this (a)
  double carbody_cg_to_secondary_m;         // secondary plane below carbody CG
  double bogie_cg_to_secondary_m;           // secondary plane above bogie CG
  double bogie_cg_to_primary_m;             // primary plane below bogie CG (wheelset CG = axle height)

  // Wheel-rail contact
  double wheel_radius_m;        // nominal rolling radius r0
  double conicity;              // effective conicity lambda (pure cone: tan(contact angle))
  double friction_coefficient;  // mu
  double rail_crown_radius_m;   // transverse radius of the rail head (Hertz)
  double youngs_modulus_Pa;     // wheel and rail steel
  double poisson_ratio;
  double flange_clearance_m;        // dead band delta_f before the flange touches
  double flange_stiffness_N_per_m;  // rail lateral stiffness seen at the flange
  double flange_damping_Ns_per_m;
  double rail_vertical_stiffness_N_per_m;  // per wheel, knife-edge on flexible rail
  double rail_vertical_damping_Ns_per_m;
  double creep_reference_speed_mps;  // creepages are slip velocity / max(V, this): see vehicle_dynamics.hpp

  // Wheel-rail profile contact: the track the contact-geometry table was built for (with
  // wheel_radius_m as the nominal rolling radius). With it the flange stiffness and damping are
  // the rail's lateral support, the rail vertical ones its vertical support; conicity, contact
  // spacing, rail crown and flange clearance belong to the conical contact only.
  double rail_inclination;  // tan of the rails' inclination toward the track centre (1:40: 0.025)
  double track_gauge_m;
  double gauge_depth_m;  // the gauge is measured this far below the top of the rails
  double flange_back_spacing_m;

  CreepLaw creep_law;
  ContactModel contact_model;
  ProfileName wheel_profile;         // "S1002", or a measured profile's name
  ProfileName rail_profile;          // "60E1", ...
  std::uint64_t contact_table_hash;  // the table's content hash (FNV-1a of its bytes): which table
};

}  // namespace derail::model
