// `derail simulate` as a library call: the documented CSV columns, determinism, wheel lift shown as
// "lift", option validation.
#include "derail/tools/simulate_command.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace derail::tools;

namespace {
std::string run_to_string(const SimulateOptions& o, int* rc = nullptr) {
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  const int status = run_simulate(o, out, err);
  if (rc != nullptr) *rc = status;
  std::string text;
  std::rewind(out);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, out)) > 0;) text.append(buf, n);
  std::fclose(out);
  std::fclose(err);
  return text;
}
}  // namespace

TEST(SimulateCommand, CsvHeaderIsTheDocumentedColumnOrder) {
  std::string expected = "t_s,speed_mps";
  for (int ws = 1; ws <= 4; ++ws) {
    for (const char* s : {"L", "R"}) {
      const std::string w = std::to_string(ws) + s;
      expected += ",Y_" + w + "_N,Q_" + w + "_N,dq_" + w;
    }
  }
  for (int ws = 1; ws <= 4; ++ws) expected += ",y_w" + std::to_string(ws) + "_m,psi_w" + std::to_string(ws) + "_rad";
  expected += ",dq_max,dq_max_wheel,status";
  EXPECT_EQ(simulate_csv_header(), expected);
}

TEST(SimulateCommand, SameArgumentsSameBytes) {
  SimulateOptions o;
  o.speed_kmh = 250;
  o.radius_m = 2500;
  o.cant_mm = 100;
  o.seconds = 3;
  o.y0_mm = 5;
  o.csv = "-";
  const std::string a = run_to_string(o), b = run_to_string(o);
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, b);
}

TEST(SimulateCommand, LiftedWheelIsReportedAsLiftNotANumber) {
  // 560 km/h on R = 3000 m without cant: 0.82 g unbalanced, the inner wheels lift.
  SimulateOptions o;
  o.speed_kmh = 560;
  o.radius_m = 3000;
  o.seconds = 1;
  o.csv = "-";
  const std::string csv = run_to_string(o);
  EXPECT_NE(csv.find(",lift,"), std::string::npos);
  EXPECT_NE(csv.find("lift"), std::string::npos);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
}

namespace {
// The value of a CSV column in a data row.
std::string column(const std::string& header, const std::string& row, const std::string& name) {
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      cells.push_back(line.substr(start, comma - start));
    cells.push_back(line.substr(start));
    return cells;
  };
  const auto h = split(header), r = split(row);
  for (std::size_t i = 0; i < h.size() && i < r.size(); ++i)
    if (h[i] == name) return r[i];
  return "";
}
}  // namespace

// The row at t = 0 carries the run's speed, so its forces must be those of the run at that speed:
// on straight track from the centred state the leading wheel's Y/Q at t = 0 equals the first
// tick's within 0.002 (5 ms barely moves the state), while at standstill it is the cone's
// tan(delta) = 0.05 of the tread normal force (0.04 away).
TEST(SimulateCommand, FirstRowIsEvaluatedWithTheRunsInput) {
  SimulateOptions o;
  o.speed_kmh = 300;
  o.seconds = 0.02;
  o.csv = "-";
  const std::string csv = run_to_string(o);
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = csv.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(csv.substr(start, nl - start));
  ASSERT_GE(lines.size(), 3u);
  const double t0 = std::stod(column(lines[0], lines[1], "dq_1L"));
  const double t1 = std::stod(column(lines[0], lines[2], "dq_1L"));
  EXPECT_EQ(column(lines[0], lines[1], "t_s"), "0.000");
  EXPECT_NEAR(t0, t1, 0.002);
  EXPECT_LT(t0, 0.03) << "t = 0 looks like standstill";
}

TEST(SimulateCommand, ValidationNamesTheOption) {
  SimulateOptions o;
  o.speed_kmh = 100;
  EXPECT_EQ(validate(o), "");
  o.every = 0;
  EXPECT_NE(validate(o).find("--every"), std::string::npos);
  o.every = 1;
  o.cant_mm = 100;  // without a curve
  EXPECT_NE(validate(o).find("--cant-mm"), std::string::npos);
  o.cant_mm = 0;
  o.seconds = 0;
  EXPECT_NE(validate(o).find("--seconds"), std::string::npos);
  o.seconds = 1;
  o.vehicle.vehicle = "/nonexistent.toml";
  int rc = 0;
  run_to_string(o, &rc);
  EXPECT_EQ(rc, 2);
}
