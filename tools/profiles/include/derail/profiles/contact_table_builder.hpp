#pragma once
// The model's contact-geometry table (derail/model/contact_table.hpp) from the rigid contact
// search (contact_search.hpp) on a uniform grid of lateral shifts -y_max ... +y_max.
//
// Per row and wheel, at most two points are kept: the touching one and the other with the
// smallest gap within the tolerance. They are put in the table's two slots by continuity, row by
// row outward from y = 0: a point continues the branch of the previous row's point nearest to it
// along the wheel if that is within kBranchStep_m, and takes the other slot otherwise, so that
// interpolating between two rows never blends two different contact patches.
#include <memory>
#include <string>

#include "derail/model/contact_table.hpp"
#include "derail/profiles/contact_search.hpp"

namespace derail::profiles {

inline constexpr double kBranchStep_m = 1e-3;

struct ContactTableOptions {
  double y_max_m = 0.015;  // rows from -y_max to +y_max
  double y_step_m = 5e-5;
  ContactSearchOptions search;
};

struct ContactTableBuild {
  bool ok = false;
  std::unique_ptr<model::ContactTable> table;  // about 330 kB: on the heap
  std::string error;
};

ContactTableBuild build_contact_table(const WheelsetTrack& track, const ContactTableOptions& options = {});

// Figures of a table for reports and checks (left wheel, y >= 0; the right one mirrors it).
struct ContactTableSummary {
  // The first shift at which the touching point's contact angle reaches 45 degrees (the flange
  // flank); NaN if it never does in the table.
  double flange_contact_y_m = 0.0;
  double largest_contact_angle_rad = 0.0;  // over all rows and wheels
  double largest_contact_angle_y_m = 0.0;
  int two_point_rows = 0;            // rows with a second point on the left wheel, y >= 0
  double first_two_point_y_m = 0.0;  // NaN if none
};
ContactTableSummary summarize_contact_table(const model::ContactTable& table);

// Rolling-radius difference r_left - r_right of the touching points at row i.
double rolling_radius_difference_m(const model::ContactTableRow& row);

}  // namespace derail::profiles
