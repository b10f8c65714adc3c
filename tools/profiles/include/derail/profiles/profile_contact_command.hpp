#pragma once
// `derail profile contact`: one wheelset on its track at a prescribed lateral shift, yaw, vertical
// load per wheel, speed and friction, evaluated by the model's own profile contact
// (model::profile_wheelset_contact_detail: the phases the tick runs). Per wheel and patch the
// contact point, angle, Hertz semi-axes, normal force, creepages and creep forces; per wheel Y, Q
// and Y/Q.
//
// The set-up: the contact-geometry table is built from the profiles and the track (the options of
// `derail profile table`); the wheelset stands at its shift y with the table's rigid roll there
// (so each wheel is looked up exactly at y), rolls at V with yaw psi and no other velocity, and
// the vertical load of each wheel is brought to the prescribed Q by raising or lowering that
// wheel's rail (bisection on the interference: the rail force per wheel is what is prescribed, as
// in a contact code's stand-alone case). The spin is the model's own: the balance of the creep
// torques (no traction). Material, friction, creep law and the creep reference speed V_c
// (creepages are slip / max(V, V_c), as in the tick) are options; the track's supports are the
// built-in vehicles'.
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "derail/model/profile_contact.hpp"
#include "derail/profiles/profile_commands.hpp"

namespace derail::profiles {

struct ProfileContactOptions {
  ProfileGeometryOptions geometry;
  double shift_mm = 0.0;  // wheelset's lateral shift on its track, + to the left
  double yaw_mrad = 0.0;  // + turns left
  double load_kn = 50.0;  // vertical load of each wheel
  double speed_mps = 10.0;
  double friction = 0.36;
  std::string creep = "heuristic";  // or linear
  double youngs_modulus_gpa = 210.0;
  double poisson = 0.3;
  double creep_reference_mps = 5.0;  // V_c: creepages are slip / max(V, V_c)
  std::string csv;                   // "" a text summary, "-" standard output, else a file
};

// "" if usable, else a message naming the option.
std::string validate(const ProfileContactOptions& o);

struct ContactEvaluation {
  bool ok = false;
  std::string error;  // names the option or file when !ok
  double shift_m = 0.0, yaw_rad = 0.0, roll_rad = 0.0, z_m = 0.0;
  std::array<double, 2> rail_offset_m{};  // each wheel's rail raised by this to carry the load
  model::ProfileWheelsetDetail detail;
};

// Builds the table and evaluates the contact (the set-up above).
ContactEvaluation evaluate_contact(const ProfileContactOptions& o);
// The same on a table already built (for a sweep over shifts: one table, one view).
struct ContactSetup;
ContactEvaluation evaluate_contact(const ContactSetup& setup, const ProfileContactOptions& o);

// A built table with the model's view of it and the contact parameters of the options.
struct ContactSetup {
  GeometryBuild build;
  std::vector<model::ContactGeometryRow> rows;
  model::ContactGeometry geometry{};
  model::ProfileContactParams params{};
  std::string error;
};
// `setup` must stay where it is (its view points into its own rows).
void prepare_contact(const ProfileContactOptions& o, ContactSetup& setup);

std::string contact_csv_header();
std::string contact_csv(const ContactEvaluation& e);

int run_profile_contact(const ProfileContactOptions& o, std::FILE* out, std::FILE* err);

}  // namespace derail::profiles
