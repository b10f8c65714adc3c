#include "derail/model/parameter_sets.hpp"

#include "derail/model/builtin_contact_lookup.hpp"

namespace derail::model {
namespace {

ProfileName profile_name(const char* name) {
  ProfileName n{};
  for (std::size_t i = 0; name[i] != '\0' && i + 1 < n.size(); ++i) n[i] = name[i];
  return n;
}

// Manchester Benchmark vehicle 1 lateral bump stop: 25 mm free, then the published force table.
BumpStop manchester_bump_stop() {
  BumpStop b;
  b.free_gap_m = 0.025;
  b.points = 5;
  b.deflection_m = {0.030, 0.040, 0.050, 0.060, 0.065};
  b.force_N = {600.0, 3730.0, 11580.0, 29200.0, 230000.0};
  return b;
}

}  // namespace

VehicleParams default_high_speed_vehicle() {
  VehicleParams p{};
  // Inertia: the high-speed 31-DOF set of public model code (docs/physics.md, "Parameter sets").
  p.carbody_mass_kg = 29000.0;
  p.carbody_roll_inertia_kgm2 = 1.0401e5;
  p.carbody_pitch_inertia_kgm2 = 1.42887e6;
  p.carbody_yaw_inertia_kgm2 = 1.33816e6;
  p.bogie_mass_kg = 2430.0;
  p.bogie_roll_inertia_kgm2 = 1970.0;
  p.bogie_pitch_inertia_kgm2 = 1320.0;
  p.bogie_yaw_inertia_kgm2 = 2420.0;
  p.wheelset_mass_kg = 1744.0;
  p.wheelset_roll_inertia_kgm2 = 855.0;
  p.wheelset_yaw_inertia_kgm2 = 855.0;
  p.wheelset_spin_inertia_kgm2 = 120.0;  // choice: middle of the typical 100-150 kg m^2

  p.primary_kx_N_per_m = 9.49e6;
  p.primary_ky_N_per_m = 3.99e6;
  p.primary_kz_N_per_m = 6.26e5;
  p.primary_cx_Ns_per_m = 0.0;  // not in the source set; none there
  p.primary_cy_Ns_per_m = 0.0;  // not in the source set; none there
  p.primary_cz_Ns_per_m = 3.0e4;

  p.secondary_kx_N_per_m = 1.12e5;
  p.secondary_ky_N_per_m = 1.12e5;
  p.secondary_kz_N_per_m = 2.78e5;
  p.secondary_cx_Ns_per_m = 3.5e5;
  p.secondary_cy_Ns_per_m = 5.0e4;
  p.secondary_cz_Ns_per_m = 4.5e4;
  p.secondary_yaw_stiffness_Nm_per_rad = 0.0;  // the longitudinal secondary springs give it
  // Choices (the source set has none; without them the carbody rolls and drifts unrealistically):
  // a typical high-speed anti-roll bar, and the Manchester vehicle's lateral bump stop.
  p.anti_roll_stiffness_Nm_per_rad = 1.5e6;
  p.lateral_bump_stop = manchester_bump_stop();

  p.half_bogie_spacing_m = 7.85;
  p.half_wheelbase_m = 1.25;
  p.primary_lateral_semi_spacing_m = 1.0;
  p.secondary_lateral_semi_spacing_m = 1.23;
  p.half_contact_spacing_m = 0.7175;
  p.carbody_cg_to_secondary_m = 0.75;
  p.bogie_cg_to_secondary_m = 0.42;
  p.bogie_cg_to_primary_m = 0.20;

  // Contact choices: r0 typical for high-speed wheels; conicity at the low end of 0.05-0.15 (new
  // high-speed profiles); mu = 0.36, the value at which Nadal with a 70 degree flange gives 1.2.
  p.wheel_radius_m = 0.43;
  p.conicity = 0.05;
  p.friction_coefficient = 0.36;
  p.rail_crown_radius_m = 0.30;
  p.youngs_modulus_Pa = 2.1e11;
  p.poisson_ratio = 0.3;
  // Flange: clearance and rail lateral stiffness of the hunting literature (Cooperrider vehicle;
  // True, Kaas-Petersen); a light damping of the rail's lateral motion (damping ratio ~0.15).
  p.flange_clearance_m = 9.1e-3;
  p.flange_stiffness_N_per_m = 1.4679e7;
  p.flange_damping_Ns_per_m = 5.0e4;
  // Track seen by one wheel (knife-edge on a flexible rail): 7e7 N/m, damping ratio ~0.2 in bounce.
  p.rail_vertical_stiffness_N_per_m = 7.0e7;
  p.rail_vertical_damping_Ns_per_m = 1.0e5;
  p.creep_reference_speed_mps = 5.0;

  p.creep_law = CreepLaw::heuristic;

  // Profile contact: new S1002 wheels on new 60E1 rails inclined 1:40, standard gauge 1435 mm
  // (EN 13848: 14 mm below the running surface), flange backs 1360 mm; the table is built in.
  p.contact_model = ContactModel::profile;
  p.wheel_profile = profile_name("S1002");
  p.rail_profile = profile_name("60E1");
  p.rail_inclination = 1.0 / 40.0;
  p.track_gauge_m = 1.435;
  p.gauge_depth_m = 0.014;
  p.flange_back_spacing_m = 1.360;
  use_builtin_contact_table(p);
  return p;
}

bool use_builtin_contact_table(VehicleParams& p) {
  const ContactGeometry* g =
      find_builtin_contact_geometry(p.wheel_profile.data(), p.rail_profile.data(), p.rail_inclination, p.track_gauge_m,
                                    p.gauge_depth_m, p.flange_back_spacing_m, p.wheel_radius_m);
  p.contact_table_hash = g != nullptr ? g->table_hash : 0;
  return g != nullptr;
}

VehicleParams manchester_benchmark_vehicle() {
  VehicleParams p = default_high_speed_vehicle();  // contact and track choices are shared
  p.carbody_mass_kg = 32000.0;
  p.carbody_roll_inertia_kgm2 = 56800.0;
  p.carbody_pitch_inertia_kgm2 = 1.97e6;
  p.carbody_yaw_inertia_kgm2 = 1.97e6;
  p.bogie_mass_kg = 2615.0;
  p.bogie_roll_inertia_kgm2 = 1722.0;
  p.bogie_pitch_inertia_kgm2 = 1476.0;
  p.bogie_yaw_inertia_kgm2 = 3067.0;
  p.wheelset_mass_kg = 1813.0;
  p.wheelset_roll_inertia_kgm2 = 1120.0;
  p.wheelset_spin_inertia_kgm2 = 112.0;
  p.wheelset_yaw_inertia_kgm2 = 1120.0;

  p.primary_kx_N_per_m = 31.391e6;
  p.primary_ky_N_per_m = 3.884e6;
  p.primary_kz_N_per_m = 1.22e6;
  p.primary_cx_Ns_per_m = 15.0e3;
  p.primary_cy_Ns_per_m = 2.0e3;
  p.primary_cz_Ns_per_m = 4.0e3;

  p.secondary_kx_N_per_m = 160.0e3;
  p.secondary_ky_N_per_m = 160.0e3;
  p.secondary_kz_N_per_m = 430.0e3;
  p.secondary_cx_Ns_per_m = 0.0;
  p.secondary_cy_Ns_per_m = 32.0e3;
  p.secondary_cz_Ns_per_m = 20.0e3;
  p.secondary_yaw_stiffness_Nm_per_rad = 10.5e3;
  p.anti_roll_stiffness_Nm_per_rad = 940.0e3;
  p.lateral_bump_stop = manchester_bump_stop();

  // CG heights 1.8 / 0.6 / 0.46 m above rail. Not published: lateral spacings (1.0 m both) and
  // the secondary plane height (1.0 m above rail).
  p.half_bogie_spacing_m = 9.5;
  p.half_wheelbase_m = 1.28;
  p.primary_lateral_semi_spacing_m = 1.0;
  p.secondary_lateral_semi_spacing_m = 1.0;
  p.half_contact_spacing_m = 0.75;
  p.bogie_cg_to_primary_m = 0.6 - 0.46;
  p.bogie_cg_to_secondary_m = 1.0 - 0.6;
  p.carbody_cg_to_secondary_m = 1.8 - 1.0;

  p.wheel_radius_m = 0.46;
  p.conicity = 0.15;  // choice: a worn-profile equivalent conicity (conical contact)
  p.friction_coefficient = 0.32;
  use_builtin_contact_table(p);  // the default's profiles and track at this wheel radius
  return p;
}

std::optional<VariedParameter> parse_varied_parameter(std::string_view name) {
  if (name == "Kpz") return VariedParameter::Kpz;
  if (name == "Kpy") return VariedParameter::Kpy;
  if (name == "Csz") return VariedParameter::Csz;
  if (name == "Csy") return VariedParameter::Csy;
  return std::nullopt;
}

std::optional<Stiffness> parse_stiffness(std::string_view name) {
  if (name == "soft") return Stiffness::soft;
  if (name == "hard") return Stiffness::hard;
  return std::nullopt;
}

const char* to_string(VariedParameter p) {
  switch (p) {
    case VariedParameter::Kpz: return "Kpz";
    case VariedParameter::Kpy: return "Kpy";
    case VariedParameter::Csz: return "Csz";
    case VariedParameter::Csy: return "Csy";
  }
  return "?";
}

const char* to_string(Stiffness s) { return s == Stiffness::soft ? "soft" : "hard"; }

double variant_value(VariedParameter p, Stiffness s) {
  const bool soft = s == Stiffness::soft;
  switch (p) {
    case VariedParameter::Kpz: return soft ? 50.0e3 : 500.0e3;  // paper: 50 / 500 kN/m
    case VariedParameter::Csz:
      return soft ? 10.0e3 : 300.0e3;  // paper: 10 / 300 kN s/m
    // The paper gives no values for these two. Choices: a quarter and 2.5 times the default
    // 3.99 MN/m primary lateral stiffness; a fifth and four times the default 50 kN s/m damper.
    case VariedParameter::Kpy: return soft ? 1.0e6 : 1.0e7;
    case VariedParameter::Csy: return soft ? 10.0e3 : 200.0e3;
  }
  return 0.0;
}

void apply_variant(VehicleParams& params, VariedParameter p, Stiffness s) {
  const double v = variant_value(p, s);
  switch (p) {
    case VariedParameter::Kpz: params.primary_kz_N_per_m = v; break;
    case VariedParameter::Kpy: params.primary_ky_N_per_m = v; break;
    case VariedParameter::Csz: params.secondary_cz_Ns_per_m = v; break;
    case VariedParameter::Csy: params.secondary_cy_Ns_per_m = v; break;
  }
}

}  // namespace derail::model
