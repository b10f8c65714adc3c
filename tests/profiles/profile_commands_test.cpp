// `derail profile table` and `conicity` as library calls (tools/profiles/profile_commands.hpp): the
// files they write, their CSV columns, and errors that name the option or the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "derail/model/contact_table.hpp"
#include "derail/profiles/profile_commands.hpp"

using namespace derail;
namespace fs = std::filesystem;

namespace {

struct Captured {
  int status = 0;
  std::string out, err;
};

std::string slurp(std::FILE* f) {
  std::string s;
  std::rewind(f);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  std::fclose(f);
  return s;
}

template <class Options, class Run>
Captured run(const Options& o, Run r) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  Captured c;
  c.status = r(o, out, err);
  c.out = slurp(out);
  c.err = slurp(err);
  return c;
}

Captured table(const profiles::ProfileTableOptions& o) { return run(o, profiles::run_profile_table); }
Captured conicity(const profiles::ProfileConicityOptions& o) { return run(o, profiles::run_profile_conicity); }

profiles::ProfileGeometryOptions small() {
  profiles::ProfileGeometryOptions g;
  g.y_max_mm = 3.0;
  g.step_mm = 0.1;
  return g;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string temp_dir() {
  const fs::path d = fs::path(testing::TempDir()) / ("profile_commands_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

}  // namespace

TEST(ProfileTableCommand, WritesTheCsvWithUnitsInEveryColumnAndABinaryTableThatParses) {
  const std::string dir = temp_dir();
  profiles::ProfileTableOptions o;
  o.geometry = small();
  o.csv = dir + "/t.csv";
  o.out = dir + "/t.table";
  const Captured c = table(o);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("61 rows"), std::string::npos) << c.out;
  std::istringstream csv(read_file(o.csv));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, profiles::contact_table_csv_header());
  const std::vector<std::string> columns = split(header);
  EXPECT_EQ(columns.front(), "y_mm");
  for (const std::string& col : columns) {
    const bool has_unit = col.ends_with("_mm") || col.ends_with("_deg") || col.ends_with("_mrad") ||
                          col.ends_with("_1pm") || col.ends_with("_count");
    EXPECT_TRUE(has_unit) << col;
  }
  int rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(split(line).size(), columns.size()) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 61);
  const std::string bytes = read_file(o.out);
  auto t = std::make_unique<model::ContactTable>();
  ASSERT_EQ(
      model::parse_contact_table(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), *t),
      model::ContactTableStatus::ok);
  EXPECT_EQ(t->row_count, 61);
  EXPECT_DOUBLE_EQ(t->y_min_m(), -0.003);
  // Nothing but the two files is left in the directory (no temporaries).
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2);
  fs::remove_all(dir);
}

TEST(ProfileTableCommand, CsvToStandardOutputWithTheSummaryOnStandardError) {
  profiles::ProfileTableOptions o;
  o.geometry = small();
  o.csv = "-";
  const Captured c = table(o);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(c.out.rfind(profiles::contact_table_csv_header() + "\n-3.0000,", 0), 0u) << c.out.substr(0, 200);
  EXPECT_NE(c.err.find("S1002 on 60E1 1:40"), std::string::npos) << c.err;
}

TEST(ProfileTableCommand, ErrorsNameTheOptionOrTheFileAndWriteNothing) {
  const std::string dir = temp_dir();
  profiles::ProfileTableOptions o;
  o.geometry = small();
  o.geometry.wheel = "S1003";
  Captured c = table(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.err,
            "derail profile table: --wheel: 'S1003' is neither a built-in wheel profile (S1002) nor a FILE.csv\n");

  o.geometry = small();
  o.geometry.rail = dir + "/missing.csv";
  c = table(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.err, "derail profile table: --rail " + dir + "/missing.csv: cannot open file\n");

  o.geometry = small();
  o.geometry.gauge_mm = 1200.0;
  o.geometry.flange_back_mm = 1360.0;
  c = table(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.err, "derail profile table: --flange-back-mm: 1360 mm must be above 300 mm and below the gauge\n");

  o.geometry = small();
  o.geometry.y_max_mm = 30.0;
  o.geometry.step_mm = 0.01;
  c = table(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("--y-max-mm / --step-mm: 6001 rows, more than the table's 1024"), std::string::npos) << c.err;

  o.geometry = small();
  o.geometry.inclination = 2.0;
  c = table(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("--inclination: 2 is not 1:N"), std::string::npos) << c.err;

  // Rails lean toward the track centre: a negative N (leaning outward) is refused, as is one past
  // 1:1000 (upright: 0).
  for (const auto& [n, text] : {std::pair{-5.0, "-5"}, std::pair{-40.0, "-40"}, std::pair{1001.0, "1001"}}) {
    o.geometry = small();
    o.geometry.inclination = n;
    c = table(o);
    EXPECT_EQ(c.status, 2) << n;
    EXPECT_NE(c.err.find("--inclination: " + std::string(text) + " is not 1:N with 5 <= N <= 1000"), std::string::npos)
        << c.err;
  }

  o.geometry = small();
  o.out = dir + "/no/such/dir/t.table";
  c = table(o);
  EXPECT_EQ(c.status, 1);
  EXPECT_NE(c.err.find("cannot create " + dir + "/no/such/dir/t.table.tmp."), std::string::npos) << c.err;

  o.out = "-";
  c = table(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("--out"), std::string::npos);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 0);
  fs::remove_all(dir);
}

TEST(ProfileTableCommand, AMeasuredProfileFileWithABadLineIsNamedWithItsLine) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/wheel.csv";
  {
    std::ofstream f(path);
    f << "y_mm,z_mm\n-70,9.5\n-60,25\n-50,27\nx,1\n";
  }
  profiles::ProfileTableOptions o;
  o.geometry = small();
  o.geometry.wheel = path;
  const Captured c = table(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.err, "derail profile table: --wheel " + path + ":5: column 1 (y_mm): not a number 'x'\n");
  fs::remove_all(dir);
}

// A profile spans tens of mm: points far outside (which made the contact search allocate by the
// span, std::length_error at +-1e300 mm, 2.2 GB at +-1e6 mm) are refused with the file, line and
// column, as bad input (status 2), before anything is built.
TEST(ProfileConicityCommand, AProfileSpanningFarMoreThanAProfileIsRefusedWithItsLine) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/wheel.csv";
  for (const char* far : {"1e300", "1e6", "200.5"}) {
    {
      std::ofstream f(path);
      f << "y_mm,z_mm\n-" << far << ",0\n-1,0\n1,0\n" << far << ",0\n";
    }
    profiles::ProfileConicityOptions o;
    o.geometry = small();
    o.geometry.y_max_mm = 6.0;
    o.geometry.wheel = path;
    const Captured c = conicity(o);
    EXPECT_EQ(c.status, 2) << far;
    EXPECT_NE(c.err.find("derail profile conicity: --wheel " + path + ":2: column 1 (y_mm): -"), std::string::npos)
        << c.err;
    EXPECT_NE(c.err.find("is outside -200 ... 200 mm"), std::string::npos) << c.err;
    EXPECT_EQ(c.out, "");
  }
  fs::remove_all(dir);
}

TEST(ProfileConicityCommand, PrintsOneLinePerAmplitudeAndRefusesOneBeyondTheTable) {
  profiles::ProfileConicityOptions o;
  o.geometry = small();
  o.geometry.y_max_mm = 4.0;
  o.amplitudes_mm = {1.0, 3.0};
  Captured c = conicity(o);
  ASSERT_EQ(c.status, 0) << c.err;
  std::istringstream lines(c.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "amplitude_mm,equivalent_conicity,equivalent_conicity_harmonic");
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("1,0.", 0), 0u) << line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("3,0.1", 0), 0u) << line;
  o.amplitudes_mm = {5.0};
  c = conicity(o);
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.err,
            "derail profile conicity: --amplitude-mm: 5 mm is not in (0, 4] mm (the table's range, --y-max-mm)\n");
}
