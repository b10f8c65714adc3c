// The measured-geometry CSV reader (io/track/irregularity_csv.hpp): values and unit conversion,
// comments and CRLF, and every error with the file, the line and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "derail/track/irregularity_csv.hpp"

using namespace derail;

namespace {

const std::string kHeader(track::kIrregularityCsvHeader);

std::string error_of(const std::string& text) {
  const auto r = track::parse_irregularity_csv(text, "t.csv");
  EXPECT_FALSE(r.ok) << text;
  return r.error;
}

}  // namespace

TEST(IrregularityCsv, ReadsValuesInMillimetresAsMetres) {
  const std::string text =
      "# measured 2024-05-01, line 4711\n"
      "\n" +
      kHeader +
      "\r\n"
      "0,0,0,0,0\r\n"
      "# a comment between rows\n"
      "0.25, 1.5 ,-2,+3.25,4e-1\r\n"
      "0.5,0,0,0,0";  // no final newline
  const auto r = track::parse_irregularity_csv(text, "t.csv");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.track.size(), 3u);
  EXPECT_EQ(r.track.distance_at(1), 0.25);
  const auto& v = r.track.values_at(1);
  EXPECT_EQ(v[track::TrackIrregularity::left_lateral], 1.5e-3);
  EXPECT_EQ(v[track::TrackIrregularity::right_lateral], -2e-3);
  EXPECT_EQ(v[track::TrackIrregularity::left_vertical], 3.25e-3);
  EXPECT_EQ(v[track::TrackIrregularity::right_vertical], 0.4e-3);
  // Into the model's track point: left = index 0, right = 1; rate = slope x speed.
  model::TrackPoint p;
  r.track.apply(0.125, 10.0, p);
  EXPECT_DOUBLE_EQ(p.rail_lateral_m[0], 0.75e-3);
  EXPECT_DOUBLE_EQ(p.rail_lateral_m[1], -1e-3);
  EXPECT_DOUBLE_EQ(p.rail_lateral_rate_mps[0], 1.5e-3 / 0.25 * 10.0);
  EXPECT_DOUBLE_EQ(p.rail_vertical_m[1], 0.2e-3);
}

TEST(IrregularityCsv, ErrorsNameFileLineAndReason) {
  const std::string h = kHeader + "\n";
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n0.25,0,0.1x,0,0\n"), "t.csv:3: column 3 (right_lateral_mm): bad number '0.1x'");
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n0.25,0,,0,0\n"), "t.csv:3: column 3 (right_lateral_mm): bad number ''");
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n# c\n0.25,0,nan,0,0\n"), "t.csv:4: column 3 (right_lateral_mm): bad number 'nan'");
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n0.25,inf,0,0,0\n"), "t.csv:3: column 2 (left_lateral_mm): bad number 'inf'");
  EXPECT_EQ(error_of(h + "0,0,0,0\n"), "t.csv:2: wrong column count: expected 5, found 4");
  EXPECT_EQ(error_of(h + "0,0,0,0,0,0\n"), "t.csv:2: wrong column count: expected 5, found 6");
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n1,0,0,0,0\n0.5,0,0,0,0\n"),
            "t.csv:4: distance 0.5 m is not greater than the previous 1 m (decreasing or repeated distance)");
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n0,0,0,0,0\n"),
            "t.csv:3: distance 0 m is not greater than the previous 0 m (decreasing or repeated distance)");
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n"), "t.csv: 1 data rows, at least 2 needed");
  EXPECT_EQ(error_of("# only a comment\n"), "t.csv: no header (expected '" + kHeader + "')");
  EXPECT_EQ(error_of("# c\ndistance_m,left_lateral_mm,right_lateral_mm,left_vertical_mm\n0,0,0,0\n"),
            "t.csv:2: expected the header '" + kHeader +
                "', found 'distance_m,left_lateral_mm,right_lateral_mm,left_vertical_mm'");
  // Units are part of the header: metres in a mm column are not silently accepted.
  EXPECT_NE(error_of("distance_m,left_lateral_m,right_lateral_m,left_vertical_m,right_vertical_m\n0,0,0,0,0\n")
                .find("t.csv:1: expected the header"),
            std::string::npos);
  EXPECT_EQ(error_of(h + "0,0,0,0,0\n1,0,0,0,0 x\n"), "t.csv:3: column 5 (right_vertical_mm): bad number '0 x'");
}

TEST(IrregularityCsv, LoadsAFileAndNamesAMissingOne) {
  const std::string path = ::testing::TempDir() + "irregularity_csv_test.csv";
  {
    std::ofstream f(path);
    f << kHeader << "\n0,0,0,0,0\n1,1,1,1,1\n2,zz,0,0,0\n";
  }
  auto r = track::load_irregularity_csv(path);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, path + ":4: column 2 (left_lateral_mm): bad number 'zz'");
  {
    std::ofstream f(path);
    f << kHeader << "\n0,0,0,0,0\n1,1,1,1,1\n2,0,0,0,0\n";
  }
  r = track::load_irregularity_csv(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.track.size(), 3u);
  std::remove(path.c_str());
  r = track::load_irregularity_csv(path);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, path + ": cannot open file");
}

TEST(IrregularityCsv, GeneratedTrackRoundTripsThroughCsv) {
  track::SpectrumOptions o;
  o.length_m = 300.0;
  const auto gen = track::TrackIrregularity::from_spectrum(track::Spectrum::german_low, 3, o);
  ASSERT_TRUE(gen.ok());
  const std::string csv = track::irregularity_to_csv(gen.track, "german-low, seed 3\nperiod 300 m");
  EXPECT_EQ(csv.rfind("# german-low, seed 3\n# period 300 m\n" + kHeader + "\n", 0), 0u);
  const auto back = track::parse_irregularity_csv(csv, "gen.csv");
  ASSERT_TRUE(back.ok) << back.error;
  ASSERT_EQ(back.track.size(), gen.track.size());
  for (std::size_t i = 0; i < gen.track.size(); ++i) {
    EXPECT_EQ(back.track.distance_at(i), gen.track.distance_at(i));
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(back.track.values_at(i)[c], gen.track.values_at(i)[c], 1e-18);  // m; mm/1000 rounding
  }
}
