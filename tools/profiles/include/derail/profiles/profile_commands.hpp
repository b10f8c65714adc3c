#pragma once
// `derail profile table` and `derail profile conicity`: the work,
// with options as plain structs; the option parsing is in profile_cli.cpp.
//
//  table:    the contact-geometry table of a wheelset on its track, as CSV (--csv FILE or - for
//            standard output; columns in contact_table_csv_header()) and/or the model's binary
//            table (--out FILE.table); without either a summary.
//  conicity: equivalent conicity (EN 15302) at amplitudes 1 ... 6 mm, or at --amplitude-mm.
// mm and degrees at this edge only; SI inside.
#include <cstdio>
#include <string>
#include <vector>

#include "derail/model/contact_table.hpp"
#include "derail/profiles/contact_table_builder.hpp"

namespace derail::profiles {

struct ProfileGeometryOptions {
  std::string wheel = "S1002";  // or a measured FILE.csv
  std::string rail = "60E1";    // or a measured FILE.csv
  double inclination = 40.0;    // rails inclined 1:N toward the track centre; 0 upright
  double gauge_mm = 1435.0;
  double gauge_depth_mm = 14.0;    // gauge measured this far below the top of the rails
  double flange_back_mm = 1360.0;  // flange-back spacing of the wheelset
  double radius_mm = 460.0;        // nominal rolling radius (at the taping line)
  double y_max_mm = 15.0;          // table rows from -y_max to +y_max
  double step_mm = 0.05;
  double two_point_gap_mm = 0.1;  // a second contact point is reported up to this gap
};

struct ProfileTableOptions {
  ProfileGeometryOptions geometry;
  std::string csv;  // "" none, "-" standard output, else a file
  std::string out;  // "" none, else the binary table file
};

struct ProfileConicityOptions {
  ProfileGeometryOptions geometry;
  std::vector<double> amplitudes_mm;  // empty: 1, 2, 3, 4, 5, 6 mm
};

// "" if the options are usable, else a message naming the option and the reason.
std::string validate(const ProfileGeometryOptions& o);

// Loads the profiles and builds the table; `error` names the file or option on failure.
struct GeometryBuild {
  ContactTableBuild table;
  std::string error;
};
GeometryBuild build_from_options(const ProfileGeometryOptions& o);

// Returns the process exit status (0 fine, 1 failed, 2 bad options); messages go to `err`.
int run_profile_table(const ProfileTableOptions& o, std::FILE* out, std::FILE* err);
int run_profile_conicity(const ProfileConicityOptions& o, std::FILE* out, std::FILE* err);

// The table as CSV: one row per lateral shift, the touching point of each wheel first, then its
// second point (empty cells where there is none).
std::string contact_table_csv_header();
std::string contact_table_csv(const model::ContactTable& table);

}  // namespace derail::profiles
