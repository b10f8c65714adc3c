// The scenario TOML parser: a full scenario reads into the structs; every error names the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "derail/hil/scenario_toml.hpp"

using namespace derail;
using namespace derail::hil;

namespace {

const char* const kValid = R"(
name = "demo"
description = "a demo"
duration_s = 20.0
monitor_config = "cfg/mon.toml"
jitter_ms = 0.5
seed = 9
transport = "dds"

[rates]
vehicle_motion_hz = 50
track_preview_hz = 5

[monitor.prediction]
enabled = false

[[route]]
length_m = 500

[[route]]
length_m = 3000
radius_m = 1500
direction = "right"
cant_mm = 150
entry_transition_m = 200
exit_transition_m = 100

[speed]
by = "distance"
points = [[0, 100], [400, 200.5]]

[irregularity]
spectrum = "german-high"
seed = 4

[[fault]]
kind = "crc"
message = ["VehicleMotion", "TrackGeometry"]
start_s = 3
end_s = 4
rate_hz = 10000

[[fault]]
kind = "out_of_range"
message = "TrackGeometry"
signal = "TG_CantMm"
start_s = 5
end_s = 6

[[expect.level]]
level = "critical"
earliest_s = 7
latest_s = 9
reason = "wheel_lift"

[[expect.max_level]]
name = "quiet start"
level = "normal"
to_s = 5
live_level = "caution"

[[expect.dq_max]]
from_s = 1
at_most = 0.5
offline_only = true

[[expect.flag]]
flag = "frames_rejected_last_second"
present = false
to_s = 2.5

[[expect.safe_speed]]
at_least_kmh = 240
at_most_kmh = 250

[[expect.period]]
from_s = 3
to_s = 6
reference_from_s = 7
reference_to_s = 10
min_rate_hz = 150
max_overrun_ratio = 3
)";

std::string error_of(const std::string& text) {
  const ScenarioResult r = parse_scenario(text, "dir/demo.toml");
  EXPECT_FALSE(r.ok) << "parsed although it should not:\n" << text;
  return r.error;
}

std::string with(const std::string& extra) {
  // Root keys of `extra` come before any table; its tables follow the minimal scenario's.
  return "duration_s = 10\n" + extra + "\n[speed]\nconstant_kmh = 100\n[[route]]\nlength_m = 100\n";
}

}  // namespace

TEST(ScenarioToml, FullScenarioReadsIntoTheStructs) {
  const ScenarioResult r = parse_scenario(kValid, "dir/demo.toml");
  ASSERT_TRUE(r.ok) << r.error;
  const Scenario& s = r.scenario;
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.monitor_config, "dir/cfg/mon.toml");  // relative to the scenario file
  EXPECT_NE(s.monitor_inline.find("enabled = false"), std::string::npos) << s.monitor_inline;
  EXPECT_EQ(s.transport, Transport::dds);
  EXPECT_DOUBLE_EQ(s.rates.vehicle_motion_hz, 50.0);
  EXPECT_DOUBLE_EQ(s.rates.track_geometry_hz, 20.0);  // default kept
  EXPECT_DOUBLE_EQ(s.rates.track_preview_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.jitter_ms, 0.5);
  EXPECT_EQ(s.seed, 9U);
  ASSERT_EQ(s.route.size(), 2U);
  EXPECT_FALSE(s.route[1].left);
  EXPECT_DOUBLE_EQ(s.route[1].curvature_per_m(), -1.0 / 1500.0);
  EXPECT_DOUBLE_EQ(s.route[1].exit_transition_m, 100.0);
  EXPECT_TRUE(s.speed.by_distance);
  ASSERT_EQ(s.speed.points.size(), 2U);
  EXPECT_DOUBLE_EQ(s.speed.points[1].speed_kmh, 200.5);
  ASSERT_TRUE(s.irregularity.has_value());
  EXPECT_EQ(s.irregularity->spectrum, "german-high");
  ASSERT_EQ(s.faults.size(), 2U);
  EXPECT_EQ(s.faults[0].kind, FaultKind::crc);
  EXPECT_EQ(s.faults[0].messages.size(), 2U);
  EXPECT_DOUBLE_EQ(s.faults[0].rate_hz, 10000.0);
  EXPECT_EQ(s.faults[1].raw, 65535);  // default: the field's maximum
  ASSERT_EQ(s.expect.level.size(), 1U);
  EXPECT_EQ(s.expect.level[0].level, monitor::AlertLevel::critical);
  EXPECT_EQ(s.expect.level[0].reason, monitor::AlertReason::wheel_lift);
  EXPECT_EQ(s.expect.level[0].name, "level[0] critical");
  ASSERT_EQ(s.expect.max_level.size(), 1U);
  EXPECT_EQ(s.expect.max_level[0].name, "quiet start");
  EXPECT_EQ(s.expect.max_level[0].live_level, monitor::AlertLevel::caution);
  EXPECT_DOUBLE_EQ(s.expect.max_level[0].to_s, 5.0);
  EXPECT_TRUE(s.expect.dq_max[0].offline_only);
  EXPECT_DOUBLE_EQ(s.expect.dq_max[0].to_s, 20.0);  // window defaults to the whole run
  EXPECT_EQ(s.expect.flag[0].bit, monitor::status_flag::frames_rejected_last_second);
  EXPECT_FALSE(s.expect.flag[0].present);
  EXPECT_DOUBLE_EQ(s.expect.safe_speed[0].at_most_kmh, 250.0);
  ASSERT_EQ(s.expect.period.size(), 1U);
  EXPECT_EQ(s.expect.period[0].name, "period[0]");
  EXPECT_DOUBLE_EQ(s.expect.period[0].reference_to_s, 10.0);
  EXPECT_DOUBLE_EQ(s.expect.period[0].min_rate_hz, 150.0);
  EXPECT_DOUBLE_EQ(s.expect.period[0].max_overrun_ratio, 3.0);
  EXPECT_DOUBLE_EQ(s.expect.period[0].min_rate_ratio, 0.9);  // defaults
  EXPECT_DOUBLE_EQ(s.expect.period[0].offline_rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(s.expect.period[0].offline_rate_tolerance, 0.005);
}

// The parser takes exactly the codec's reason identifiers (can::to_string of every DA_Reason value).
TEST(ScenarioToml, EveryAlertReasonOfTheFrameSetParses) {
  for (const monitor::AlertReason reason : monitor::kAlertReasons) {
    const std::string text = std::string(
                                 "name = \"demo\"\nduration_s = 5.0\n[[route]]\nlength_m = 100\n[speed]\n"
                                 "constant_kmh = 100.0\n[[expect.level]]\nlevel = \"caution\"\nreason = \"") +
                             std::string(monitor::to_string(reason)) + "\"\n";
    const ScenarioResult r = parse_scenario(text, "dir/demo.toml");
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scenario.expect.level.size(), 1u);
    EXPECT_EQ(r.scenario.expect.level[0].reason, reason);
  }
  const ScenarioResult bad = parse_scenario(
      "name = \"demo\"\nduration_s = 5.0\n[[route]]\nlength_m = 100\n[speed]\nconstant_kmh = 100.0\n"
      "[[expect.level]]\nlevel = \"caution\"\nreason = \"unloading\"\n",
      "dir/demo.toml");
  ASSERT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("expect.level[0].reason"), std::string::npos) << bad.error;
  EXPECT_NE(bad.error.find("wheel_unloading"), std::string::npos) << bad.error;
  EXPECT_NE(bad.error.find("track_shift_force"), std::string::npos) << bad.error;
}

TEST(ScenarioToml, CriterionExpectationsReadAndTheirErrorsNameTheKey) {
  const std::string base =
      "name = \"demo\"\nduration_s = 5.0\n[[route]]\nlength_m = 100\n[speed]\nconstant_kmh = 100.0\n";
  const ScenarioResult r =
      parse_scenario(base +
                         "[[expect.criterion]]\ncriterion = \"en14363_track_shift\"\nearliest_s = 1\n"
                         "latest_s = 4\nfirst = true\ndq_below = 0.65\n",
                     "dir/demo.toml");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.scenario.expect.criterion.size(), 1u);
  const CriterionExpectation& x = r.scenario.expect.criterion[0];
  EXPECT_EQ(x.criterion, monitor::Criterion::en14363_track_shift);
  EXPECT_TRUE(x.present);
  EXPECT_TRUE(x.first);
  EXPECT_EQ(x.earliest_s, 1.0);
  EXPECT_EQ(x.latest_s, 4.0);
  ASSERT_TRUE(x.dq_below.has_value());
  EXPECT_EQ(*x.dq_below, 0.65);
  EXPECT_EQ(x.name, "criterion[0] en14363_track_shift");
  for (const monitor::Criterion c : monitor::kCriteria) {
    EXPECT_TRUE(
        parse_scenario(base + "[[expect.criterion]]\ncriterion = \"" + std::string(monitor::to_string(c)) + "\"\n",
                       "dir/demo.toml")
            .ok)
        << monitor::to_string(c);
  }
  const ScenarioResult unknown =
      parse_scenario(base + "[[expect.criterion]]\ncriterion = \"prudhomme\"\n", "dir/demo.toml");
  ASSERT_FALSE(unknown.ok);
  EXPECT_NE(unknown.error.find("expect.criterion[0].criterion"), std::string::npos) << unknown.error;
  EXPECT_NE(unknown.error.find("weinstock_axle_sum"), std::string::npos) << unknown.error;
  const ScenarioResult contradiction = parse_scenario(
      base + "[[expect.criterion]]\ncriterion = \"fra_wheel_lv\"\npresent = false\nfirst = true\n", "dir/demo.toml");
  ASSERT_FALSE(contradiction.ok);
  EXPECT_NE(contradiction.error.find("expect.criterion[0].present"), std::string::npos) << contradiction.error;
}

TEST(ScenarioToml, PeriodErrorsNameTheKey) {
  EXPECT_EQ(error_of(with("[[expect.period]]\nfrom_s = 3\nto_s = 6\n")),
            "dir/demo.toml: key 'expect.period[0].reference_from_s': missing (required)");
  EXPECT_EQ(error_of(with("[[expect.period]]\nfrom_s = 3\nto_s = 4\nreference_from_s = 7\nreference_to_s = 10\n")),
            "dir/demo.toml: key 'expect.period[0].to_s': the window must span at least 2 s (MonitorHealth is 1 Hz)");
  EXPECT_EQ(error_of(with("[[expect.period]]\nreference_from_s = 7\nreference_to_s = 10\nmin_rate_ratio = 1.5\n")),
            "dir/demo.toml: key 'expect.period[0].min_rate_ratio': must be in [0, 1], not 1.5");
  EXPECT_EQ(error_of(with("[[expect.period]]\nreference_from_s = 7\nreference_to_s = 10\nrate = 1\n")),
            "dir/demo.toml: key 'expect.period[0].rate': unknown key");
}

TEST(ScenarioToml, ErrorsNameTheFileTheKeyAndTheReason) {
  EXPECT_EQ(error_of(with("[[route]]\nlength_m = 100\nradius = 5\n")),
            "dir/demo.toml: key 'route[0].radius': unknown key");
  EXPECT_NE(error_of(with("[[route]]\nlength_m = 100\nradius_m = -5\n"))
                .find("key 'route[0].radius_m': must be in [0, 1e+07], not -5"),
            std::string::npos);
  EXPECT_NE(error_of("[speed]\nconstant_kmh = 1\n[[route]]\nlength_m = 1\n").find("key 'duration_s': missing"),
            std::string::npos);
  EXPECT_NE(error_of(with("[[expect.level]]\nlevel = \"red\"\n")).find("key 'expect.level[0].level': 'red' is not"),
            std::string::npos);
  EXPECT_NE(error_of(with("[[expect.flag]]\nflag = \"lift\"\n")).find("key 'expect.flag[0].flag'"), std::string::npos);
  EXPECT_NE(error_of(with("[[fault]]\nkind = \"melt\"\nstart_s = 1\n")).find("key 'fault[0].kind': 'melt' is not"),
            std::string::npos);
  EXPECT_NE(error_of(with("[[fault]]\nkind = \"drop\"\nstart_s = 1\n")).find("key 'fault[0].message': missing"),
            std::string::npos);
  EXPECT_NE(error_of(with("[[fault]]\nkind = \"unknown_ids\"\nstart_s = 1\nend_s = 2\nrate_hz = 5\nids = [0x110]\n"))
                .find("key 'fault[0].ids': 0x110 is VehicleMotion"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          with(
              "[[fault]]\nkind = \"out_of_range\"\nmessage = \"VehicleMotion\"\nsignal = \"TG_CantMm\"\nstart_s = 1\n"))
          .find("key 'fault[0].signal': 'TG_CantMm' is not a signal of VehicleMotion"),
      std::string::npos);
  EXPECT_NE(error_of(with("name = \"other\"\n")).find("key 'name': 'other' differs from the file name 'demo'"),
            std::string::npos);
  EXPECT_NE(error_of(with("[[expect.max_level]]\nlevel = \"caution\"\nfrom_s = 5\nto_s = 2\n"))
                .find("key 'expect.max_level[0].to_s'"),
            std::string::npos);
  EXPECT_NE(error_of(with("[[expect.dq_max]]\nfrom_s = 1\n")).find("key 'expect.dq_max[0]': needs at_least or at_most"),
            std::string::npos);
  EXPECT_NE(error_of(with("transport = \"pigeon\"\n")).find("key 'transport': 'pigeon' is not can or dds"),
            std::string::npos);
  EXPECT_NE(error_of("duration_s = 10\n[speed]\nconstant_kmh = 100\n").find("key 'route': missing"), std::string::npos);
  EXPECT_NE(error_of(with("[speed2]\n")).find("key 'speed2': unknown key"), std::string::npos);
}

TEST(ScenarioToml, SyntaxErrorsNameTheFileAndLine) {
  const std::string e = error_of("duration_s = = 3\n");
  EXPECT_EQ(e.rfind("dir/demo.toml:1:", 0), 0U) << e;
  EXPECT_NE(e.find("TOML syntax"), std::string::npos) << e;
}

TEST(ScenarioToml, MissingFileIsNamed) {
  const ScenarioResult r = load_scenario("/nonexistent/x.toml");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "/nonexistent/x.toml: cannot read: No such file or directory");
}

TEST(ScenarioToml, TheLibraryScenariosAllParse) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(DERAIL_SOURCE_DIR) + "/hil/scenarios")) {
    if (e.path().extension() != ".toml") continue;
    const ScenarioResult r = load_scenario(e.path().string());
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.scenario.description.empty()) << e.path();
    ++n;
  }
  EXPECT_GE(n, 11);
}

// Every accepted scenario is generated in bounded time and memory (input_generator.hpp): each
// refusal below names the key. Before, duration_s = 1e5 (then accepted up to 1e6) took 3.2 GB
// and std::bad_alloc (57 MB per 1000 s), and rate_hz = 1e-20 overflowed the storm's period into
// a frame every nanosecond (std::bad_alloc after 1.7 GB).
TEST(ScenarioToml, DurationsAndStormsThatWouldNotFitInMemoryAreRefusedNamingTheKey) {
  const std::string base = "[speed]\nconstant_kmh = 100\n[[route]]\nlength_m = 100000\n";
  EXPECT_NE(error_of("duration_s = 1e5\n" + base).find("key 'duration_s': must be in [0.1, 3600], not 100000"),
            std::string::npos);
  EXPECT_TRUE(parse_scenario("duration_s = 3600\n" + base, "dir/demo.toml").ok);  // an hour at the default rates

  // The highest rates for an hour: 10.8 million frames.
  const std::string fast =
      "duration_s = 3600\n[rates]\nvehicle_motion_hz = 1000\ntrack_geometry_hz = 1000\ntrack_preview_hz = 1000\n";
  const std::string e = error_of(fast + base);
  EXPECT_NE(e.find("key 'duration_s': 3600 s at these rates gives 10800000 frames, more than the 1000000"),
            std::string::npos)
      << e;

  const auto storm = [&](const std::string& rate) {
    return "duration_s = 100\n" + base +
           "[[fault]]\nkind = \"crc\"\nmessage = \"VehicleMotion\"\nstart_s = 1\nend_s = 100\nrate_hz = " + rate + "\n";
  };
  EXPECT_NE(error_of(storm("1e-20")).find("key 'fault[0].rate_hz': 1e-20 Hz: must be 0 (none) or at least 0.01 Hz"),
            std::string::npos);
  EXPECT_NE(error_of(storm("100000")).find("key 'fault[0].rate_hz': 100000 Hz from 1 s: the scenario gives"),
            std::string::npos);
  EXPECT_TRUE(parse_scenario(storm("0.01"), "dir/demo.toml").ok);
  EXPECT_TRUE(parse_scenario(storm("5000"), "dir/demo.toml").ok);  // 495 000 storm frames

  // The generator scans the speed points, route segments and faults for each frame: at most 1000 each.
  std::string points = "duration_s = 10\n[[route]]\nlength_m = 100\n[speed]\npoints = [";
  for (int i = 0; i <= 1000; ++i) points += "[" + std::to_string(i) + ", 100],";
  points += "]\n";
  EXPECT_NE(error_of(points).find("key 'speed.points': 1001 points, at most 1000"), std::string::npos);
  std::string routes = "duration_s = 10\n[speed]\nconstant_kmh = 100\n";
  for (int i = 0; i <= 1000; ++i) routes += "[[route]]\nlength_m = 100\n";
  EXPECT_NE(error_of(routes).find("key 'route': 1001 tables, at most 1000"), std::string::npos);
}
