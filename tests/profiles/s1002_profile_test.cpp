// The S1002 wheel profile (EN 13715) against the defining points of its sections: where adjacent
// sections meet, the flange tip, the flank angle, the flange thickness and the taping line.
#include <gtest/gtest.h>

#include <cmath>

#include "derail/model/deterministic_math.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/profiles/s1002_wheel.hpp"

using namespace derail::profiles;

TEST(S1002, AdjacentSectionsMeetWithinOneThousandthOfAMillimetreAndInSlopeWithin1e3) {
  const auto sections = s1002_sections();
  for (int i = 0; i + 1 < 8; ++i) {
    // Section i (toward the field side) begins where section i + 1 ends.
    const double s = sections[static_cast<std::size_t>(i)].s_begin_mm;
    ASSERT_DOUBLE_EQ(s, sections[static_cast<std::size_t>(i + 1)].s_end_mm);
    const ProfileSample a = s1002_section_sample_mm(i, s);
    const ProfileSample b = s1002_section_sample_mm(i + 1, s);
    EXPECT_NEAR(a.z_m, b.z_m, 1e-3) << sections[static_cast<std::size_t>(i)].name << "/"
                                    << sections[static_cast<std::size_t>(i + 1)].name << " at S = " << s;
    EXPECT_NEAR(a.slope, b.slope, 1e-3) << sections[static_cast<std::size_t>(i)].name << "/"
                                        << sections[static_cast<std::size_t>(i + 1)].name << " at S = " << s;
  }
  EXPECT_DOUBLE_EQ(sections.front().s_end_mm, 60.0);
  EXPECT_DOUBLE_EQ(sections.back().s_begin_mm, -70.0);  // the flange back
}

TEST(S1002, FlangeTipIs28mmAboveTheTapingLineAtSMinus55WithinANanometre) {
  const S1002Wheel w;
  double best = -1.0, best_s = 0.0;
  for (int k = 0; k <= 13000; ++k) {
    const double s_mm = -69.9 + 0.01 * k;
    if (s_mm > 60.0) break;
    const double f_mm = w.at(s_mm / 1000.0).z_m * 1000.0;
    if (f_mm > best) best = f_mm, best_s = s_mm;
  }
  EXPECT_NEAR(best, 28.0, 1e-6);
  EXPECT_NEAR(best_s, -55.0, 0.01);
  EXPECT_NEAR(w.at(-0.055).z_m, 0.028, 1e-12);
}

TEST(S1002, StraightFlankIsThe70DegreeFlangeAngleWithinAHundredthOfADegreeAndTheSteepestPartOfTheFlange) {
  const ProfileSample e = s1002_section_sample_mm(4, -39.0);  // section E
  const double angle_deg = derail::model::deterministic_atan(-e.slope) * 180.0 / derail::model::kPi;
  EXPECT_NEAR(angle_deg, 70.0, 0.01);
  EXPECT_EQ(e.second_derivative_1pm, 0.0);
  // Between the flange root and the tip, nothing is steeper than the flank.
  const S1002Wheel w;
  double steepest = 0.0;
  for (double s_mm = -60.0; s_mm <= -26.0; s_mm += 0.01) steepest = std::max(steepest, -w.at(s_mm / 1000.0).slope);
  EXPECT_NEAR(steepest, 2.747477419, 1e-6);
}

TEST(S1002, FlangeIs32_5mmThick10mmAboveTheTapingLineWithinAHundredthOfAMillimetre) {
  // EN 13715: the nominal S1002 flange thickness, measured 10 mm above the taping line from the
  // flange back (S = -70 mm).
  const S1002Wheel w;
  double lo = -45.0, hi = -30.0;  // F decreases from the flank toward the root
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (lo + hi);
    (w.at(m / 1000.0).z_m * 1000.0 > 10.0 ? lo : hi) = m;
  }
  EXPECT_NEAR(0.5 * (lo + hi) + 70.0, 32.5, 0.01);
}

TEST(S1002, TapingLineIsTheOriginAndTheCurveIsTheSectionsInSIUnits) {
  const S1002Wheel w;
  EXPECT_EQ(w.at(0.0).z_m, 0.0);
  for (const double s_mm : {-65.0, -52.0, -45.0, -39.0, -36.0, -30.0, 0.0, 15.0, 45.0}) {
    int section = 7;
    for (int i = 0; i < 8; ++i)
      if (s_mm >= s1002_sections()[static_cast<std::size_t>(i)].s_begin_mm) {
        section = i;
        break;
      }
    const ProfileSample mm = s1002_section_sample_mm(section, s_mm);
    const ProfileSample si = w.at(s_mm / 1000.0);
    EXPECT_NEAR(si.z_m, mm.z_m / 1000.0, 1e-15) << s_mm;
    EXPECT_NEAR(si.slope, mm.slope, 1e-12) << s_mm;
    EXPECT_NEAR(si.second_derivative_1pm, mm.second_derivative_1pm * 1000.0, 1e-9) << s_mm;
  }
  // Second derivative against a central difference of the slope (tread, section B).
  const double h = 1e-6;
  EXPECT_NEAR(w.at(0.005).second_derivative_1pm, (w.at(0.005 + h).slope - w.at(0.005 - h).slope) / (2 * h), 1e-5);
}
