// The profile contact (S1002 on 60E1, the built-in table of the default vehicle):
//  - the contact angle reaches the S1002 flank's 70 degrees (atan 2.747477419, its defining slope)
//    within the table, plus the wheelset's rigid roll there, and the model's output reports it;
//  - the centred wheel at rest carries Q0 (an eighth of the weight), each wheel alike;
//  - through the tread-to-flange-root jump (a two-point region of the rigid table; with the roll
//    held at 0 at positions 5.4 to 5.8 mm, from 7.5 to 18 degrees) the wheel's lateral force at
//    constant vertical load is continuous: the load passes from one patch to the other by their
//    approaches (and a patch the table drops while it still carries load is faded out over a row),
//    so that its largest change over 0.1 um of shift is at most a fifth of that over 1 um (a step
//    would not shrink with the interval), and over 1 um at most 15 % of the 11 kN it changes
//    across the jump (a single touching patch would jump by all of it at once);
//  - a wheel past the table is flagged.
#include <gtest/gtest.h>

#include <cmath>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/profile_contact.hpp"
#include "derail/model/vehicle.hpp"

using namespace derail::model;

namespace {
double angle_deg(const ContactPatch& p) { return std::atan2(p.sin_angle, p.cos_angle) * 180.0 / M_PI; }
}  // namespace

TEST(ProfileContact, ContactAngleReachesTheS1002FlankWithinTheTableAndTheOutputReportsIt) {
  const VehicleDynamics d(default_high_speed_vehicle());
  const ContactGeometry& g = *d.profile_contact_params().geometry;
  const double flank_deg = std::atan(2.747477419) * 180.0 / M_PI;  // S1002 section E
  double largest = 0.0, at_position = 0.0;
  for (double pos = 0.0; pos < 0.012; pos += 1e-6) {
    const WheelPatches w = lookup_wheel_patches(g, 0, pos, pos);
    for (int k = 0; k < kContactPointsPerWheel; ++k)
      if (((w.present >> k) & 1u) && angle_deg(w.patch[k]) > largest) {
        largest = angle_deg(w.patch[k]);
        at_position = pos;
      }
  }
  EXPECT_GT(largest, flank_deg);
  EXPECT_LT(largest, flank_deg + 0.5);  // the flank tilted by the rigid roll (3 mrad there)

  // The output: wheelset 1 pressed onto its left flank at that position (z lowered by the rigid
  // height: the static interference there), at rest.
  const WheelPatches w = lookup_wheel_patches(g, 0, at_position, at_position);
  double height = -1.0;
  for (int k = 0; k < kContactPointsPerWheel; ++k)
    if ((w.present >> k) & 1u) height = std::fmax(height, w.patch[k].rigid_height_m);
  StateVector x = StateVector::Zero();
  x[dof_index(VehicleState::wheelset(0), Dof::y)] = at_position;
  x[dof_index(VehicleState::wheelset(0), Dof::z)] = height;
  StateVector xdot;
  TickOutput out;
  d.derivative(TrackFrame::from(TrackInput{}), 0.0, x, xdot, &out);
  const WheelOutput& left = out.wheel[static_cast<unsigned>(wheel_index(0, 0))];
  ASSERT_FALSE(left.lifted);
  EXPECT_TRUE(left.flange_contact);
  EXPECT_NEAR(left.contact_angle_rad * 180.0 / M_PI, largest, 0.05);
}

TEST(ProfileContact, CentredWheelsAtRestCarryAnEighthOfTheWeightWithin1e9) {
  for (const VehicleParams& p : {default_high_speed_vehicle(), manchester_benchmark_vehicle()}) {
    const Vehicle v(p);
    const double q0 = v.dynamics().total_mass_kg() * kGravity_mps2 / 8.0;
    for (const WheelOutput& w : v.output().wheel) EXPECT_NEAR(w.Q_N, q0, 1e-9 * q0);
  }
}

TEST(ProfileContact, LateralForceAtConstantLoadIsContinuousThroughTheTreadToFlangeRootJump) {
  const VehicleDynamics d(default_high_speed_vehicle());
  const ProfileContactParams& c = d.profile_contact_params();
  const double P = d.static_wheel_load_N();
  TrackPoint rail{};
  rail.rail_vertical_m[1] = -0.02;  // the right wheel off its rail: the left carries P alone
  // The height at which the left wheel carries P at shift y, at rest (bisection on z).
  auto left_wheel_at = [&](double y) {
    double lo = -0.01, hi = 0.01;
    WheelsetContact w{};
    for (int i = 0; i < 100; ++i) {
      const double z = 0.5 * (lo + hi);
      w = profile_wheelset_contact(c, WheelsetMotion{y, z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, rail, 0.0, 0.0);
      if (w.wheel[0].Q_N > P)
        lo = z;  // pressed in too far: lift it
      else
        hi = z;
    }
    return w.wheel[0];
  };
  const double from_y = 5.2e-3, to_y = 6.0e-3;
  auto largest_change = [&](double step, double& first, double& last) {
    double previous = left_wheel_at(from_y).Y_N, largest = 0.0;
    first = previous;
    for (double y = from_y + step; y <= to_y; y += step) {
      const double now = left_wheel_at(y).Y_N;
      largest = std::fmax(largest, std::fabs(now - previous));
      previous = now;
    }
    last = previous;
    return largest;
  };
  double first = 0.0, last = 0.0;
  const double per_micrometre = largest_change(1e-6, first, last);
  const double per_tenth = largest_change(1e-7, first, last);
  const double change = std::fabs(last - first);
  EXPECT_GT(change, 5000.0) << "the region spans the jump";
  EXPECT_LT(per_micrometre, 0.15 * change) << "no step of the lateral force";
  EXPECT_LT(per_tenth, 0.2 * per_micrometre) << "the change shrinks with the interval: continuous";
  RecordProperty("lateral_force_change_N", std::to_string(change));
  RecordProperty("largest_change_per_um_N", std::to_string(per_micrometre));
}

TEST(ProfileContact, AWheelPastTheTableIsFlagged) {
  Vehicle v(default_high_speed_vehicle());
  VehicleState s;
  // 30 mm: beyond the table's last row (15 mm of shift, 21 mm of position with its rigid roll).
  s.pos(VehicleState::wheelset(0), Dof::y) = 0.03;
  v.set_state(s);
  const TickOutput& out = v.step(TrackInput::uniform(10.0, 0.0, 0.0));
  EXPECT_NE(out.status & kStatusBeyondContactTable, 0);
  char name[96];
  status_to_chars(kStatusBeyondContactTable, name, static_cast<int>(sizeof name));
  EXPECT_STREQ(name, "beyond_table");
}
