#pragma once
// Every scalar field of VehicleParams, once: its name (the key of a parameter file), the member,
// its plausible range with the range's source (the one table of bounds: the parameter-file reader
// and the settings-block parser both check it), and a comment for a written file. The parameter-file reader and
// writer and the canonical hash (vehicle_params_hash.hpp) iterate this table, so a field is written
// down once; the static_assert below fails when a field is added to VehicleParams but not here.
#include <array>

#include "derail/model/vehicle_params.hpp"

namespace derail::model {

// Where a plausible range comes from (docs/physics.md, "Plausible ranges"): a wide band around
// the values of real rail vehicles and track, not a design limit. Every built-in set, the source
// paper's soft/hard variants and every vehicle file the tests ship lie inside.
namespace plausible_source {
inline constexpr const char* kMass = "rail vehicles from a light railcar to a heavy locomotive";
inline constexpr const char* kInertia = "mass x (size / 2)^2 of such bodies";
inline constexpr const char* kSuspension =
    "primary and secondary suspensions of passenger, freight and locomotive bogies";
inline constexpr const char* kGeometry = "bogie vehicles of 600 to 1676 mm gauge";
inline constexpr const char* kContact =
    "wheel-rail contact of steel wheels on steel rails (EN 13715, EN 13674-1, EN 15302)";
inline constexpr const char* kTrack = "ballasted and slab track (EN 13848, EN 13230 pads)";
inline constexpr const char* kSteel = "rail and wheel steels (EN 13674-1, EN 13262)";
inline constexpr const char* kModel = "the model's regularisation (docs/physics.md 5.3)";
}  // namespace plausible_source

struct ParamField {
  const char* key;
  double VehicleParams::*member;
  // The plausible range: a value outside [min, max] (or not finite) is refused by every reader,
  // the parameter file's and the settings block's. Inclusive at both ends.
  double min;
  double max;
  const char* unit;    // "" for a ratio
  const char* source;  // plausible_source::...
  // "KEY: outside the plausible range [MIN, MAX] UNIT": the message of a reader that cannot format
  // numbers (the settings block on the Cortex-M7); the host's readers add the value.
  const char* refusal;
  const char* comment;                                            // for a written file
  bool contains(double v) const { return v >= min && v <= max; }  // false for NaN
};

// One row per scalar field: the key is the struct field's name.
#define DERAIL_FIELD(name, lo, hi, unit, source, comment)                       \
  ParamField {                                                                  \
#name, &VehicleParams::name, lo, hi, unit, plausible_source::source,        \
        #name ": outside the plausible range [" #lo ", " #hi "] " unit, comment \
  }
inline constexpr std::array kParamFields{
    DERAIL_FIELD(carbody_mass_kg, 1000, 200000, "kg", kMass, "carbody"),
    DERAIL_FIELD(carbody_roll_inertia_kgm2, 1000, 5e6, "kg m^2", kInertia, ""),
    DERAIL_FIELD(carbody_pitch_inertia_kgm2, 1e4, 1e8, "kg m^2", kInertia, ""),
    DERAIL_FIELD(carbody_yaw_inertia_kgm2, 1e4, 1e8, "kg m^2", kInertia, ""),
    DERAIL_FIELD(bogie_mass_kg, 200, 30000, "kg", kMass, "bogie (each)"),
    DERAIL_FIELD(bogie_roll_inertia_kgm2, 10, 1e5, "kg m^2", kInertia, ""),
    DERAIL_FIELD(bogie_pitch_inertia_kgm2, 10, 1e5, "kg m^2", kInertia, ""),
    DERAIL_FIELD(bogie_yaw_inertia_kgm2, 10, 1e5, "kg m^2", kInertia, ""),
    DERAIL_FIELD(wheelset_mass_kg, 200, 5000, "kg", kMass, "wheelset (each)"),
    DERAIL_FIELD(wheelset_roll_inertia_kgm2, 10, 10000, "kg m^2", kInertia, ""),
    DERAIL_FIELD(wheelset_spin_inertia_kgm2, 0, 2000, "kg m^2", kInertia, "polar inertia about the axle"),
    DERAIL_FIELD(wheelset_yaw_inertia_kgm2, 10, 10000, "kg m^2", kInertia, ""),
    DERAIL_FIELD(primary_kx_N_per_m, 0, 5e8, "N/m", kSuspension, "primary suspension, per axlebox"),
    DERAIL_FIELD(primary_ky_N_per_m, 0, 5e8, "N/m", kSuspension, ""),
    DERAIL_FIELD(primary_kz_N_per_m, 1e4, 5e7, "N/m", kSuspension, ""),
    DERAIL_FIELD(primary_cx_Ns_per_m, 0, 1e6, "Ns/m", kSuspension, ""),
    DERAIL_FIELD(primary_cy_Ns_per_m, 0, 1e6, "Ns/m", kSuspension, ""),
    DERAIL_FIELD(primary_cz_Ns_per_m, 0, 1e6, "Ns/m", kSuspension, ""),
    DERAIL_FIELD(secondary_kx_N_per_m, 0, 1e8, "N/m", kSuspension,
                 "secondary suspension, per spring (one per side per bogie)"),
    DERAIL_FIELD(secondary_ky_N_per_m, 0, 1e8, "N/m", kSuspension, ""),
    DERAIL_FIELD(secondary_kz_N_per_m, 1e4, 1e8, "N/m", kSuspension, ""),
    DERAIL_FIELD(secondary_cx_Ns_per_m, 0, 5e6, "Ns/m", kSuspension, ""),
    DERAIL_FIELD(secondary_cy_Ns_per_m, 0, 5e6, "Ns/m", kSuspension, ""),
    DERAIL_FIELD(secondary_cz_Ns_per_m, 0, 5e6, "Ns/m", kSuspension, ""),
    DERAIL_FIELD(secondary_yaw_stiffness_Nm_per_rad, 0, 1e8, "Nm/rad", kSuspension, "per bogie"),
    DERAIL_FIELD(anti_roll_stiffness_Nm_per_rad, 0, 1e8, "Nm/rad", kSuspension, "per bogie"),
    DERAIL_FIELD(half_bogie_spacing_m, 1, 15, "m", kGeometry, "geometry"),
    DERAIL_FIELD(half_wheelbase_m, 0.4, 2.5, "m", kGeometry, ""),
    DERAIL_FIELD(primary_lateral_semi_spacing_m, 0.3, 1.5, "m", kGeometry, ""),
    DERAIL_FIELD(secondary_lateral_semi_spacing_m, 0.3, 1.7, "m", kGeometry, ""),
    DERAIL_FIELD(half_contact_spacing_m, 0.3, 1.0, "m", kGeometry, ""),
    DERAIL_FIELD(carbody_cg_to_secondary_m, 0, 3, "m", kGeometry, ""),
    DERAIL_FIELD(bogie_cg_to_secondary_m, 0, 1.5, "m", kGeometry, ""),
    DERAIL_FIELD(bogie_cg_to_primary_m, 0, 1, "m", kGeometry, ""),
    DERAIL_FIELD(wheel_radius_m, 0.15, 0.7, "m", kContact, "wheel-rail contact"),
    DERAIL_FIELD(conicity, 0.001, 0.8, "", kContact, ""),
    DERAIL_FIELD(friction_coefficient, 0.01, 0.8, "", kContact, ""),
    DERAIL_FIELD(rail_crown_radius_m, 0.05, 1.0, "m", kContact, ""),
    DERAIL_FIELD(youngs_modulus_Pa, 1.5e11, 2.5e11, "Pa", kSteel, ""),
    DERAIL_FIELD(poisson_ratio, 0.2, 0.4, "", kSteel, ""),
    DERAIL_FIELD(flange_clearance_m, 0, 0.025, "m", kContact, ""),
    DERAIL_FIELD(flange_stiffness_N_per_m, 1e6, 5e8, "N/m", kTrack, ""),
    DERAIL_FIELD(flange_damping_Ns_per_m, 0, 1e6, "Ns/m", kTrack, ""),
    DERAIL_FIELD(rail_vertical_stiffness_N_per_m, 5e6, 2e9, "N/m", kTrack, ""),
    DERAIL_FIELD(rail_vertical_damping_Ns_per_m, 0, 1e7, "Ns/m", kTrack, ""),
    DERAIL_FIELD(creep_reference_speed_mps, 0.1, 20, "m/s", kModel, "creepage = slip velocity / max(V, this)"),
    DERAIL_FIELD(
        rail_inclination, 0, 0.1, "", kTrack,
        "profile contact: the track of the contact-geometry table (tan of the rails' inclination, 1:40 = 0.025)"),
    DERAIL_FIELD(track_gauge_m, 0.6, 1.7, "m", kTrack, ""),
    DERAIL_FIELD(gauge_depth_m, 0, 0.03, "m", kTrack, ""),
    DERAIL_FIELD(flange_back_spacing_m, 0.5, 1.65, "m", kTrack, ""),
};
#undef DERAIL_FIELD

// The lateral bump stop's table (BumpStop), by the same rule.
struct BumpStopBounds {
  double max_free_gap_m = 0.1;    // free lateral travel carbody-bogie: 20-60 mm usual
  double max_deflection_m = 0.2;  // total deflection of a table point
  double max_force_N = 1e7;       // a stop's force (the Manchester table ends at 230 kN)
  const char* free_gap_refusal = "lateral_bump_stop.free_gap_m: outside the plausible range [0, 0.1] m";
  const char* deflection_refusal =
      "lateral_bump_stop.deflection_m: outside the plausible range (free_gap_m, 0.2] m, increasing";
  const char* force_refusal = "lateral_bump_stop.force_N: outside the plausible range [0, 1e7] N";
};
inline constexpr BumpStopBounds kBumpStopBounds{};

// The first implausible value of a parameter set: the field's key, its value and its refusal; key
// null if every value is plausible. Freestanding: the settings-block parser of every target uses it.
struct ImplausibleParam {
  const char* key = nullptr;
  double value = 0.0;
  const ParamField* field = nullptr;  // null for the bump stop's entries
  const char* refusal = "";
  explicit operator bool() const { return key != nullptr; }
};
constexpr ImplausibleParam find_implausible_param(const VehicleParams& p) {
  for (const ParamField& f : kParamFields) {
    const double v = p.*f.member;
    if (!f.contains(v)) return {f.key, v, &f, f.refusal};
  }
  const BumpStop& b = p.lateral_bump_stop;
  const BumpStopBounds& k = kBumpStopBounds;
  if (!(b.free_gap_m >= 0.0 && b.free_gap_m <= k.max_free_gap_m))
    return {"lateral_bump_stop.free_gap_m", b.free_gap_m, nullptr, k.free_gap_refusal};
  if (b.points < 0 || b.points > BumpStop::kMaxPoints)
    return {"lateral_bump_stop.points", static_cast<double>(b.points), nullptr, "lateral_bump_stop: at most 8 points"};
  double last = b.free_gap_m;
  for (int i = 0; i < b.points; ++i) {
    const double d = b.deflection_m[static_cast<unsigned>(i)];
    const double f = b.force_N[static_cast<unsigned>(i)];
    if (!(d > last && d <= k.max_deflection_m))
      return {"lateral_bump_stop.deflection_m", d, nullptr, k.deflection_refusal};
    if (!(f >= 0.0 && f <= k.max_force_N)) return {"lateral_bump_stop.force_N", f, nullptr, k.force_refusal};
    last = d;
  }
  return {};
}

// The scalar fields, the bump-stop table, the creep law and contact model (two bytes, padded to
// the next 8 with the profile names), the two profile names and the table hash are all of
// VehicleParams.
inline constexpr std::size_t kParamNonScalarBytes = 2 + 2 * kProfileNameBytes + 6 + sizeof(std::uint64_t);
static_assert(sizeof(VehicleParams) == sizeof(double) * kParamFields.size() + sizeof(BumpStop) + kParamNonScalarBytes,
              "a VehicleParams field is missing from kParamFields");

}  // namespace derail::model
