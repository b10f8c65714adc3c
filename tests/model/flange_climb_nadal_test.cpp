// Quasi-static flange climb: a wheel pressed against its rail by a slowly growing lateral force at
// a constant vertical load starts to climb when its Y/Q reaches Nadal's limit for the largest
// contact angle it meets, (tan d - mu) / (1 + mu tan d) (Nadal 1896), within 5 %.
//
// The rig (tests/reference/flange_climb_rig.hpp, shared with the validation report): one wheelset
// of the default vehicle with profile contact, its right wheel held off its rail so that the left
// wheel carries the whole vertical load P = Q0; yaw 40 mrad toward the rail (the creep force
// saturated against the climb as Nadal assumes); the rail as stiff laterally as vertically (the
// default lateral support lets the flange push the rail aside instead); the lateral force H grows
// from 0.3 P at 0.02 P per second. Checked: the wheel's largest Y/Q on the way, and H/P when it
// climbs (the rig's dampers hold it a little longer), both within 5 % of Nadal. Not claimed: a
// steady position for every H on the way. Between the flange root and the flank (the table's one
// sweep interval) the saturated friction, a force that follows the surface, makes some of the steep
// positions unstable, and the wheel moves between root and flank until H reaches Nadal's value.
#include <gtest/gtest.h>

#include <string>

#include "reference/flange_climb_rig.hpp"

TEST(FlangeClimb, WheelClimbsAtNadalsYOverQForItsLargestContactAngleWithin5Percent) {
  const derail::reference::FlangeClimbResult r = derail::reference::run_quasi_static_flange_climb();
  ASSERT_TRUE(r.ready);
  ASSERT_GT(r.largest_contact_angle_rad, 69.0 * M_PI / 180.0);  // S1002's flank
  ASSERT_TRUE(r.right_wheel_lifted);
  ASSERT_TRUE(r.climbed) << "the wheel never climbed (H reached " << r.lateral_at_climb_N / r.load_N << " P)";
  const double nadal = r.nadal_dq, P = r.load_N;
  EXPECT_NEAR(r.q_at_largest_N, P, 0.05 * P) << "the vertical load stays constant";
  EXPECT_NEAR(r.largest_dq, nadal, 0.05 * nadal)
      << "largest contact angle " << r.largest_contact_angle_rad * 180.0 / M_PI << " deg";
  EXPECT_NEAR(r.lateral_at_climb_N / P, nadal, 0.05 * nadal) << "the lateral force when the wheel climbs";
  RecordProperty("largest_contact_angle_deg", std::to_string(r.largest_contact_angle_rad * 180.0 / M_PI));
  RecordProperty("climb_dq", std::to_string(r.largest_dq));
  RecordProperty("nadal_dq", std::to_string(nadal));
  RecordProperty("climb_lateral_force_over_load", std::to_string(r.lateral_at_climb_N / P));
}
