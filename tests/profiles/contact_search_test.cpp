// The rigid contact search (tools/profiles/contact_search.hpp) for S1002 on 60E1 1:40: mirror
// symmetry, tangency at the touching point, agreement with an independent brute-force search,
// the flange angle and the two-point region.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "derail/model/physical_constants.hpp"
#include "derail/profiles/contact_search.hpp"
#include "profiles/profile_fixtures.hpp"

using namespace derail;
using profiles::solve_contact;

namespace {

double delta_r(const profiles::WheelsetContact& c) {
  return c.side[0].point[static_cast<std::size_t>(c.side[0].touching())].rolling_radius_m -
         c.side[1].point[static_cast<std::size_t>(c.side[1].touching())].rolling_radius_m;
}

// An independent search, sharing only the profile formulas: the rail turned and placed by dense
// sampling (top = highest sample, gauge point by linear interpolation, heights by linear
// interpolation), the wheel sampled every 0.01 mm, the smallest vertical gap taken as it comes
// and the roll found by bisection.
class BruteForce {
 public:
  BruteForce() {
    const profiles::Rail60E1 rail;
    const double t = 1.0 / 40.0, c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
    for (double u = -0.0367; u <= 0.0367; u += 2e-6) {
      const double w = rail.at(u).z_m;
      q_.push_back(u * c - w * s);
      z_.push_back(u * s + w * c);
    }
    const std::size_t top = static_cast<std::size_t>(std::max_element(z_.begin(), z_.end()) - z_.begin());
    const double z_top = z_[top];
    std::size_t i = top;
    while (z_[i] > z_top - 0.014) --i;  // the gauge side is toward smaller q
    const double f = (z_top - 0.014 - z_[i]) / (z_[i + 1] - z_[i]);
    const double q_gauge = q_[i] + f * (q_[i + 1] - q_[i]);
    for (double& q : q_) q += 0.7175 - q_gauge;
    for (double& z : z_) z -= z_top;
    // Keep the part where q increases (the turned head as a graph).
    std::size_t lo = top, hi = top;
    while (lo > 0 && q_[lo - 1] < q_[lo]) --lo;
    while (hi + 1 < q_.size() && q_[hi + 1] > q_[hi]) ++hi;
    q_ = std::vector<double>(q_.begin() + static_cast<long>(lo), q_.begin() + static_cast<long>(hi) + 1);
    z_ = std::vector<double>(z_.begin() + static_cast<long>(lo), z_.begin() + static_cast<long>(hi) + 1);
    const profiles::S1002Wheel wheel;
    for (double x = -0.0699; x <= 0.060; x += 1e-5) {
      s_.push_back(x);
      f_.push_back(wheel.at(x).z_m);
    }
  }

  struct Min {
    double gap, radius;
  };
  Min smallest_gap(int side, double y, double roll) const {
    const double sigma = side == 0 ? 1.0 : -1.0;
    const double sn = std::sin(sigma * roll), cs = std::cos(sigma * roll);
    Min best{1e9, 0.0};
    for (std::size_t k = 0; k < s_.size(); ++k) {
      const double p = 0.750 + s_[k], rho = 0.460 + f_[k];
      const double q = sigma * y + cs * p + sn * rho;
      const auto it = std::lower_bound(q_.begin(), q_.end(), q);
      if (it == q_.begin() || it == q_.end()) continue;
      const std::size_t j = static_cast<std::size_t>(it - q_.begin());
      const double zr = z_[j - 1] + (q - q_[j - 1]) / (q_[j] - q_[j - 1]) * (z_[j] - z_[j - 1]);
      const double g = sn * p - cs * rho + 0.460 - zr;
      if (g < best.gap) best = {g, rho};
    }
    return best;
  }

  // Roll and rolling-radius difference at shift y.
  std::pair<double, double> solve(double y) const {
    double lo = -0.02, hi = 0.02;
    for (int i = 0; i < 45; ++i) {
      const double m = 0.5 * (lo + hi);
      (smallest_gap(0, y, m).gap < smallest_gap(1, y, m).gap ? lo : hi) = m;
    }
    const double roll = 0.5 * (lo + hi);
    return {roll, smallest_gap(0, y, roll).radius - smallest_gap(1, y, roll).radius};
  }

 private:
  std::vector<double> q_, z_, s_, f_;
};

}  // namespace

TEST(ContactSearch, RollingRadiusDifferenceAntisymmetricToAPicometreAndZeroAtTheCentre) {
  const profiles::WheelsetTrack& track = test::s1002_on_60e1();
  const profiles::WheelsetContact centre = solve_contact(track, 0.0);
  ASSERT_TRUE(centre.ok());
  EXPECT_EQ(delta_r(centre), 0.0);
  EXPECT_EQ(centre.roll_rad, 0.0);
  for (double y = 0.0003; y <= 0.015; y += 0.0007) {
    const profiles::WheelsetContact a = solve_contact(track, y), b = solve_contact(track, -y);
    ASSERT_TRUE(a.ok() && b.ok()) << y;
    EXPECT_NEAR(delta_r(b), -delta_r(a), 1e-12) << "y = " << y;
    EXPECT_NEAR(b.roll_rad, -a.roll_rad, 1e-12) << "y = " << y;
    EXPECT_NEAR(b.vertical_m, a.vertical_m, 1e-12) << "y = " << y;
    EXPECT_GT(delta_r(a), 0.0) << "y = " << y;  // the wheel moving toward its flange runs on a larger radius
  }
}

TEST(ContactSearch, WheelAndRailSlopesEqualAtEveryTouchingPointWithin1e9) {
  const profiles::WheelsetTrack& track = test::s1002_on_60e1();
  const profiles::S1002Wheel wheel;
  for (double y = -0.012; y <= 0.012; y += 0.0011) {
    const profiles::WheelsetContact c = solve_contact(track, y);
    ASSERT_TRUE(c.ok());
    for (int side = 0; side < 2; ++side) {
      const profiles::SideContact& sc = c.side[static_cast<std::size_t>(side)];
      for (int k = 0; k < sc.count; ++k) {
        // Every reported point is a tangency (a local minimum of the gap), touching or not.
        const model::ContactPoint& p = sc.point[static_cast<std::size_t>(k)];
        const double r = (side == 0 ? 1.0 : -1.0) * c.roll_rad;
        const double f1 = wheel.at(p.wheel_lateral_m).slope;
        const double wheel_slope = (std::sin(r) - std::cos(r) * f1) / (std::cos(r) + std::sin(r) * f1);
        EXPECT_NEAR(wheel_slope, std::tan(p.contact_angle_rad), 1e-9) << "y = " << y << " side " << side;
      }
      EXPECT_EQ(sc.point[static_cast<std::size_t>(sc.touching())].gap_m, 0.0);
    }
  }
}

// Tread shifts agree to 1 micrometre in the rolling-radius difference, flange shifts to 20 (the
// brute force samples the wheel every 10 micrometres, where the flange rises 2.7 per unit).
TEST(ContactSearch, AgreesWithAnIndependentBruteForceSearch) {
  const BruteForce brute;
  const profiles::WheelsetTrack& track = test::s1002_on_60e1();
  struct Case {
    double y_m, tolerance_m;
  };
  for (const Case& k :
       {Case{0.0001, 1e-6}, Case{0.0005, 1e-6}, Case{0.001, 1e-6}, Case{0.003, 1e-6}, Case{-0.004, 1e-6},
        Case{0.0055, 4e-6}, Case{0.0065, 2e-5}, Case{0.008, 2e-5}, Case{-0.012, 2e-5}}) {
    const profiles::WheelsetContact c = solve_contact(track, k.y_m);
    ASSERT_TRUE(c.ok());
    const auto [roll, dr] = brute.solve(k.y_m);
    EXPECT_NEAR(delta_r(c), dr, k.tolerance_m) << "y = " << k.y_m;
    EXPECT_NEAR(c.roll_rad, roll, 2e-6) << "y = " << k.y_m;
  }
}

TEST(ContactSearch, ContactAngleReachesTheFlangeAngleOf70DegreesWithinADegree) {
  const model::ContactTable& t = test::s1002_table(0.015, 5e-5);
  const profiles::ContactTableSummary s = profiles::summarize_contact_table(t);
  const double deg = s.largest_contact_angle_rad * 180.0 / model::kPi;
  EXPECT_GT(deg, 69.0);
  EXPECT_LT(deg, 71.0);
  EXPECT_GT(s.largest_contact_angle_y_m, 0.0);
  EXPECT_LT(s.largest_contact_angle_y_m, 0.015);
}

TEST(ContactSearch, TwoPointRegionPresentWithASecondPointWithinTheGapToleranceAndTheJumpBetweenRows) {
  const model::ContactTable& t = test::s1002_table(0.015, 5e-5);
  const profiles::ContactTableSummary s = profiles::summarize_contact_table(t);
  EXPECT_GT(s.two_point_rows, 2);
  // Where the left wheel's touching point jumps from the tread to the flange root (about 4.5 to
  // 5 mm), the two rows around the jump both hold both points, each with a small gap.
  int jump = -1;
  for (int i = t.row_count / 2; i + 1 < t.row_count && t.y_at(i) < 0.0062; ++i) {
    const model::WheelContact& a = t.rows[static_cast<std::size_t>(i)].wheel[0];
    const model::WheelContact& b = t.rows[static_cast<std::size_t>(i + 1)].wheel[0];
    const double sa = a.point[static_cast<std::size_t>(model::touching_point(a))].wheel_lateral_m;
    const double sb = b.point[static_cast<std::size_t>(model::touching_point(b))].wheel_lateral_m;
    if (sa - sb > 0.005 && t.y_at(i) > 0.003) {
      jump = i;
      break;
    }
  }
  ASSERT_GE(jump, 0) << "no tread-to-flange-root jump of the touching point";
  EXPECT_GT(t.y_at(jump), 0.004);
  EXPECT_LT(t.y_at(jump), 0.0055);
  for (int i : {jump, jump + 1}) {
    const model::WheelContact& w = t.rows[static_cast<std::size_t>(i)].wheel[0];
    ASSERT_EQ(w.present, 3u) << "y = " << t.y_at(i);
    const model::ContactPoint& other = w.point[static_cast<std::size_t>(1 - model::touching_point(w))];
    EXPECT_GT(other.gap_m, 0.0);
    EXPECT_LE(other.gap_m, 1e-4);
  }
  // The slots follow the branches: each slot's point stays where it was from one row to the next,
  // so the lookup between the rows never blends the tread and the flange root.
  const model::ContactLookup mid = model::lookup_contact(t, 0.5 * (t.y_at(jump) + t.y_at(jump + 1)));
  for (int k = 0; k < 2; ++k) {
    const double a = t.rows[static_cast<std::size_t>(jump)].wheel[0].point[static_cast<std::size_t>(k)].wheel_lateral_m;
    const double b =
        t.rows[static_cast<std::size_t>(jump + 1)].wheel[0].point[static_cast<std::size_t>(k)].wheel_lateral_m;
    EXPECT_LT(std::fabs(a - b), 5e-4) << "slot " << k;
    EXPECT_NEAR(mid.row.wheel[0].point[static_cast<std::size_t>(k)].wheel_lateral_m, 0.5 * (a + b), 1e-12);
  }
}
