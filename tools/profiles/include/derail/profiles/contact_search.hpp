#pragma once
// Rigid wheel-rail contact of a wheelset shifted laterally on its track (no yaw): for a lateral
// shift y, the roll and height at which both wheels touch their rails, and on each wheel every
// point where the vertical gap between wheel and rail has a local minimum within a tolerance of
// touching (one point on a tread, two in the two-point region of tread and flange).
//
// Method (the usual "rigid contact" search): for a roll angle, the vertical gap g(s) between the
// wheel profile point s and the rail below it is scanned along the wheel (wheel_scan_step_m) and
// each local minimum refined (Newton on dg/ds, bracketed); the smallest is the wheel's gap. The
// roll is then solved (Newton on the difference of the two wheels' gaps, whose derivative is known
// in closed form at the minima, with bisection as a safeguard) until both gaps are equal, and the
// wheelset lowered by that gap. At a minimum the wheel and rail slopes are equal: the contact
// angle is that common slope's angle. Minima are separate points only where the gap rises at
// least prominence_m between them (measured profiles are not perfectly smooth).
#include <array>

#include "derail/model/contact_table.hpp"
#include "derail/profiles/track_placement.hpp"

namespace derail::profiles {

struct ContactSearchOptions {
  double wheel_scan_step_m = 1e-4;  // the scan along the wheel profile before refining minima
  double two_point_gap_m = 1e-4;    // a further point is reported while its gap is below this
  double prominence_m = 1e-6;
  double roll_limit_rad = 0.05;
};

inline constexpr int kMaxPointsPerWheel = 4;

struct SideContact {
  int count = 0;  // points with a gap up to two_point_gap_m, ordered along the wheel from the field side
  std::array<model::ContactPoint, kMaxPointsPerWheel> point{};
  int touching() const;  // index of the point with gap 0
};

enum class ContactSearchStatus { ok, no_contact, roll_not_converged };

struct WheelsetContact {
  ContactSearchStatus status = ContactSearchStatus::no_contact;
  double y_m = 0.0;
  double roll_rad = 0.0;              // + about x forward: the left wheel rises
  double vertical_m = 0.0;            // axle height above the rail-top plane, less the nominal radius
  std::array<SideContact, 2> side{};  // index = side: 0 left, 1 right
  bool ok() const { return status == ContactSearchStatus::ok; }
};

WheelsetContact solve_contact(const WheelsetTrack& track, double y_m, const ContactSearchOptions& options = {});

}  // namespace derail::profiles
