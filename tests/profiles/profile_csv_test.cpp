// Measured profiles from CSV (tools/profiles/profile_csv.hpp): values, units and order, each
// error with its file, line and reason, and the cubic spline through the points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "derail/profiles/profile_csv.hpp"
#include "derail/profiles/s1002_wheel.hpp"

using namespace derail::profiles;

namespace {
std::string error_of(const std::string& text) {
  const ProfileLoadResult r = parse_profile_csv(text, "w.csv");
  EXPECT_FALSE(r.ok) << text;
  return r.error;
}
}  // namespace

TEST(ProfileCsv, ReadsMillimetresAsMetresWithHeaderCommentsAndAnySeparator) {
  const std::string text =
      "# measured 2024-05-01\n"
      "y_mm,z_mm\r\n"
      "-2,0.5\n"
      "\n"
      "-1 ; 0.25\n"
      "0\t0\n"
      "# between rows\n"
      "1,  -0.25\n"
      "+2e0,-5e-1";  // no final newline
  const ProfileLoadResult r = parse_profile_csv(text, "dir/wheel_worn.csv");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.profile->size(), 5u);
  EXPECT_EQ(r.profile->name(), "wheel_worn");
  EXPECT_DOUBLE_EQ(r.profile->y_min_m(), -0.002);
  EXPECT_DOUBLE_EQ(r.profile->y_max_m(), 0.002);
  EXPECT_DOUBLE_EQ(r.profile->at(-0.001).z_m, 0.25e-3);  // passes through its points
  EXPECT_DOUBLE_EQ(r.profile->at(0.002).z_m, -0.5e-3);
}

TEST(ProfileCsv, DecreasingYIsReversedToTheSameCurve) {
  const ProfileLoadResult up = parse_profile_csv("0,1\n1,0.5\n2,0.4\n3,0.9\n4,2\n", "up.csv");
  const ProfileLoadResult down = parse_profile_csv("4,2\n3,0.9\n2,0.4\n1,0.5\n0,1\n", "down.csv");
  ASSERT_TRUE(up.ok && down.ok);
  for (double y = 0.0; y <= 0.004; y += 0.00025) {
    EXPECT_EQ(up.profile->at(y).z_m, down.profile->at(y).z_m);
    EXPECT_EQ(up.profile->at(y).slope, down.profile->at(y).slope);
  }
  EXPECT_EQ(up.profile->fingerprint(), down.profile->fingerprint());
}

TEST(ProfileCsv, ErrorNotTwoColumnsNamesFileAndLine) {
  EXPECT_EQ(error_of("y_mm,z_mm\n0,0\n1,0,7\n"), "w.csv:3: expected 2 columns (y_mm, z_mm), found 3");
  EXPECT_EQ(error_of("0,0\n1\n"), "w.csv:2: expected 2 columns (y_mm, z_mm), found 1");
}

TEST(ProfileCsv, ErrorNotANumberNamesColumnAndField) {
  EXPECT_EQ(error_of("y_mm,z_mm\n0,0\n# c\n1,0.1x\n"), "w.csv:4: column 2 (z_mm): not a number '0.1x'");
  EXPECT_EQ(error_of("0,0\n1,nan\n"), "w.csv:2: column 2 (z_mm): not a number 'nan'");
  EXPECT_EQ(error_of("0,0\ninf,1\n"), "w.csv:2: column 1 (y_mm): not a number 'inf'");
  EXPECT_EQ(error_of("0,0\n1,\n"), "w.csv:2: column 2 (z_mm): not a number ''");
  // Only the first line may be a header: text after the data is an error.
  EXPECT_EQ(error_of("0,0\ny_mm,z_mm\n"), "w.csv:2: column 1 (y_mm): not a number 'y_mm'");
}

TEST(ProfileCsv, ErrorNotMonotonicInYRepeatedOrTurningBack) {
  EXPECT_EQ(error_of("0,0\n1,0\n1,2\n"),
            "w.csv:3: y = 1 mm repeats the previous point's (y must be strictly monotonic)");
  EXPECT_EQ(error_of("0,0\n1,0\n2,0\n1.5,0\n"),
            "w.csv:4: y = 1.5 mm after 2 mm turns back: y must be strictly increasing like the rows before");
  EXPECT_EQ(error_of("3,0\n2,0\n2.5,0\n"),
            "w.csv:3: y = 2.5 mm after 2 mm turns back: y must be strictly decreasing like the rows before");
}

TEST(ProfileCsv, ErrorTooFewPoints) {
  EXPECT_EQ(error_of("y_mm,z_mm\n0,0\n1,1\n2,2\n"), "w.csv: 3 points, at least 4 needed");
  EXPECT_EQ(error_of(""), "w.csv: 0 points, at least 4 needed");
}

TEST(ProfileCsv, ErrorUnreadableFileNamesIt) {
  const ProfileLoadResult missing = load_profile_csv("/nonexistent/dir/rail.csv");
  EXPECT_FALSE(missing.ok);
  EXPECT_EQ(missing.error, "/nonexistent/dir/rail.csv: cannot open file");
  const std::string dir = testing::TempDir();
  const ProfileLoadResult directory = load_profile_csv(dir);
  EXPECT_FALSE(directory.ok);
  EXPECT_EQ(directory.error, dir + ": cannot read: is a directory");
}

TEST(ProfileCsv, LoadsAFileAndNamesItAfterItsBaseName) {
  const std::string path = testing::TempDir() + "/rail_measured_4711.csv";
  {
    std::ofstream f(path);
    f << "y_mm z_mm\n-10 -0.2\n-5 -0.05\n0 0\n5 -0.05\n10 -0.2\n";
  }
  const ProfileLoadResult r = load_profile_csv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.profile->name(), "rail_measured_4711");
  EXPECT_EQ(r.profile->size(), 5u);
  std::remove(path.c_str());
}

TEST(SplineProfile, ReproducesAStraightLineExactlyWithZeroCurvature) {
  const SplineProfile s({0.0, 0.001, 0.0025, 0.004, 0.006}, {0.001, 0.0015, 0.00225, 0.003, 0.004}, "line");
  for (double y = 0.0; y <= 0.006; y += 0.0001) {
    EXPECT_NEAR(s.at(y).z_m, 0.001 + 0.5 * y, 1e-18);
    EXPECT_NEAR(s.at(y).slope, 0.5, 1e-13);
    EXPECT_NEAR(s.at(y).second_derivative_1pm, 0.0, 1e-9);
  }
}

// S1002 sampled every 0.25 mm across the tread (section B, smooth): the spline through the
// samples is within 1e-5 mm of the analytic profile, 1e-4 in slope and 2 % in curvature.
TEST(SplineProfile, SampledS1002TreadWithinTenNanometresOfTheAnalyticProfile) {
  const S1002Wheel w;
  std::vector<double> y, z;
  for (int k = 0; k <= 200; ++k) {
    y.push_back((-25.0 + 0.25 * k) / 1000.0);
    z.push_back(w.at(y.back()).z_m);
  }
  const SplineProfile s(y, z, "sampled");
  double worst_z = 0.0, worst_slope = 0.0, worst_curv = 0.0;
  for (double y_mm = -22.0; y_mm <= 22.0; y_mm += 0.01) {
    const ProfileSample a = w.at(y_mm / 1000.0), b = s.at(y_mm / 1000.0);
    worst_z = std::max(worst_z, std::fabs(a.z_m - b.z_m));
    worst_slope = std::max(worst_slope, std::fabs(a.slope - b.slope));
    worst_curv = std::max(worst_curv, std::fabs(a.second_derivative_1pm - b.second_derivative_1pm) /
                                          std::max(std::fabs(a.second_derivative_1pm), 1.0));
  }
  EXPECT_LT(worst_z, 1e-8);
  EXPECT_LT(worst_slope, 1e-4);
  EXPECT_LT(worst_curv, 0.02);
}

// A wheel or rail profile spans tens of mm: |y| <= 200 mm, |z| <= 100 mm, at most 20000 points.
// Beyond, the contact search (which scans the span at a fixed step) allocated without bound:
// std::length_error at +-1e300 mm, 2.2 GB at +-1e6 mm.
TEST(ProfileCsv, ErrorPointsFarOutsideAProfileOrTooManyNameLineAndColumn) {
  EXPECT_EQ(error_of("y_mm,z_mm\n-1e300,0\n-1,0\n1,0\n1e300,0\n"),
            "w.csv:2: column 1 (y_mm): -1e+300 mm is outside -200 ... 200 mm (a profile spans tens of mm)");
  EXPECT_EQ(error_of("-1,0\n0,0\n1,0\n1e6,0\n"),
            "w.csv:4: column 1 (y_mm): 1e+06 mm is outside -200 ... 200 mm (a profile spans tens of mm)");
  EXPECT_EQ(error_of("-1,0\n0,100.5\n1,0\n2,0\n"),
            "w.csv:2: column 2 (z_mm): 100.5 mm is outside -100 ... 100 mm (a profile spans tens of mm)");
  // The bounds themselves are profiles.
  EXPECT_TRUE(parse_profile_csv("-200,-100\n0,0\n1,0\n200,100\n", "edge.csv").ok);

  std::string many;
  for (int i = 0; i <= static_cast<int>(kMaxProfilePoints); ++i) many += std::to_string(-150.0 + i * 0.01) + ",0\n";
  EXPECT_EQ(error_of(many), "w.csv:" + std::to_string(kMaxProfilePoints + 1) + ": more than 20000 points");
}
