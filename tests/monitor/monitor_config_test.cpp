// The monitor configuration: the example file loads; defaults; every kind of error names the key.
#include "derail/linux_port/monitor_config.hpp"
#include "derail/linux_port/monitor_setup.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

using namespace derail::monitor;
using namespace derail::linux_port;

namespace {
void expect_error(const std::string& text, const std::string& key, const std::string& reason) {
  const MonitorConfigResult r = parse_monitor_config(text, "monitor.toml");
  ASSERT_FALSE(r.ok) << text;
  EXPECT_NE(r.error.find("monitor.toml"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("'" + key + "'"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find(reason), std::string::npos) << r.error;
}
}  // namespace

TEST(MonitorConfig, ExampleFileLoadsWithTheDefaults) {
  const MonitorConfigResult r = load_monitor_config(DERAIL_SOURCE_DIR "/firmware/linux_port/monitor.example.toml");
  ASSERT_TRUE(r.ok) << r.error;
  const MonitorConfig d;
  EXPECT_EQ(d.track_quality, "german-low");  // a real track, never the ideal one
  EXPECT_EQ(r.config.track_quality, d.track_quality);
  EXPECT_EQ(r.config.inputs.speed_stale_s, d.inputs.speed_stale_s);
  EXPECT_EQ(r.config.alerts.warning_dq, 0.8);
  EXPECT_EQ(r.config.processing.mode, DqProcessing::sliding_mean_by_distance);
  EXPECT_EQ(r.config.can_interface, "can0");
  EXPECT_TRUE(resolve_settings(r.config).ok);
}

TEST(MonitorConfig, ValuesAreRead) {
  const MonitorConfigResult r = parse_monitor_config(
      "[processing]\nmode = \"duration\"\n[alerts]\nflange_angle_deg = 65\nfriction = 0.3\n[vehicle]\nvariants = "
      "[\"Kpz=hard\"]\n",
      "x.toml");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.config.processing.mode, DqProcessing::min_duration);
  ASSERT_TRUE(r.config.alerts.flange_angle_deg.has_value());
  EXPECT_EQ(*r.config.alerts.flange_angle_deg, 65.0);
  const MonitorSettingsResult s = resolve_settings(r.config);
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(s.settings.vehicle.primary_kz_N_per_m, 500e3);
}

TEST(MonitorConfig, ErrorsNameTheKeyAndReason) {
  expect_error("[alerts]\nwarnin_dq = 0.8\n", "alerts.warnin_dq", "unknown key");
  expect_error("[alerts]\nwarning_dq = \"high\"\n", "alerts.warning_dq", "must be a number");
  expect_error("[inputs]\nspeed_stale_s = -1\n", "inputs.speed_stale_s", "must be in");
  expect_error("[processing]\nmode = \"median\"\n", "processing.mode", "is not");
  expect_error("[alerts]\nfriction = 0.3\n", "alerts.flange_angle_deg", "together");
  expect_error("[realtime]\npriority = 120\n", "realtime.priority", "must be in");
  expect_error("[telemetry]\nx = 1\n", "telemetry", "unknown key");
  expect_error("inputs = 3\n", "inputs", "must be a table");
  expect_error("[track]\nquality = \"german low\"\n", "track.quality", "is not a track quality class name");
  expect_error("[track]\nquality = \"\"\n", "track.quality", "is not a track quality class name");
  expect_error("[track]\nquality = \"a-name-of-16-chr\"\n", "track.quality", "is not a track quality class name");
  expect_error("[track]\nquality = 1\n", "track.quality", "must be a string");
  const MonitorConfigResult syntax = parse_monitor_config("[alerts\n", "bad.toml");
  EXPECT_FALSE(syntax.ok);
  EXPECT_NE(syntax.error.find("bad.toml:1"), std::string::npos) << syntax.error;
  MonitorConfig c;
  c.vehicle = "/nonexistent/vehicle.toml";
  EXPECT_FALSE(resolve_settings(c).ok);
}

// [criteria]: the drivers by name (every criterion is evaluated anyway), their level, the
// standards' parameters; the example file's values are the defaults.
TEST(MonitorConfig, CriteriaAreSelectableAsAlertDrivers) {
  const MonitorConfigResult example =
      load_monitor_config(DERAIL_SOURCE_DIR "/firmware/linux_port/monitor.example.toml");
  ASSERT_TRUE(example.ok) << example.error;
  const CriteriaConfig d;
  EXPECT_EQ(example.config.criteria.drivers, d.drivers);
  EXPECT_EQ(d.drivers, criterion_bit(Criterion::en14363_track_shift));
  EXPECT_EQ(example.config.criteria.driver_level, AlertLevel::warning);
  EXPECT_EQ(example.config.criteria.track_shift_alpha, d.track_shift_alpha);
  EXPECT_EQ(example.config.criteria.flange_angle_deg, d.flange_angle_deg);
  EXPECT_EQ(example.config.criteria.fra_friction, d.fra_friction);
  EXPECT_EQ(example.config.criteria.weinstock_friction, d.weinstock_friction);
  EXPECT_EQ(example.config.criteria.duration_s, d.duration_s);

  const MonitorConfigResult r = parse_monitor_config(
      "[criteria]\ndrivers = [\"fra_wheel_lv\", \"weinstock_axle_sum\", \"japanese_duration\"]\nalert_level = "
      "\"critical\"\n"
      "track_shift_alpha = 0.85\nflange_angle_deg = 65\n",
      "m.toml");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.config.criteria.drivers, criterion_bit(Criterion::fra_wheel_lv) |
                                           criterion_bit(Criterion::weinstock_axle_sum) |
                                           criterion_bit(Criterion::japanese_duration));
  EXPECT_EQ(r.config.criteria.driver_level, AlertLevel::critical);
  EXPECT_EQ(r.config.criteria.track_shift_alpha, 0.85);
  const MonitorSettingsResult s = resolve_settings(r.config);
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(s.settings.criteria.flange_angle_deg, 65.0);
  const MonitorConfigResult none = parse_monitor_config("[criteria]\ndrivers = []\n", "m.toml");
  ASSERT_TRUE(none.ok) << none.error;
  EXPECT_EQ(none.config.criteria.drivers, 0);

  expect_error("[criteria]\ndrivers = [\"track_shift\"]\n", "criteria.drivers", "'track_shift' is not a criterion");
  expect_error("[criteria]\ndrivers = \"en14363_track_shift\"\n", "criteria.drivers", "must be an array");
  expect_error("[criteria]\nalert_level = \"normal\"\n", "criteria.alert_level", "is not");
  expect_error("[criteria]\nduration_s = 5\n", "criteria.duration_s", "must be in");
  expect_error("[criteria]\nwindow_m = 2\n", "criteria.window_m", "unknown key");
}

TEST(MonitorConfig, DdsSecurityIsRequiredOrOptional) {
  EXPECT_FALSE(MonitorConfig{}.dds_security_required);
  const MonitorConfigResult required =
      parse_monitor_config("[interfaces]\ndds = true\ndds_security = \"required\"\n", "m.toml");
  ASSERT_TRUE(required.ok) << required.error;
  EXPECT_TRUE(required.config.dds_security_required);
  const MonitorConfigResult optional = parse_monitor_config("[interfaces]\ndds_security = \"optional\"\n", "m.toml");
  ASSERT_TRUE(optional.ok) << optional.error;
  EXPECT_FALSE(optional.config.dds_security_required);
  expect_error("[interfaces]\ndds_security = \"yes\"\n", "interfaces.dds_security",
               "'yes' is not \"required\" or \"optional\"");
  expect_error("[interfaces]\ndds_security = true\n", "interfaces.dds_security", "");
}

TEST(MonitorConfig, DdsNamingIsNativeUnlessRos2IsAskedFor) {
  EXPECT_EQ(MonitorConfig{}.dds_naming, derail::dds::Naming::native);
  const MonitorConfigResult ros2 = parse_monitor_config("[interfaces]\ndds_naming = \"ros2\"\n", "m.toml");
  ASSERT_TRUE(ros2.ok) << ros2.error;
  EXPECT_EQ(ros2.config.dds_naming, derail::dds::Naming::ros2);
  const MonitorConfigResult native = parse_monitor_config("[interfaces]\ndds_naming = \"native\"\n", "m.toml");
  ASSERT_TRUE(native.ok) << native.error;
  EXPECT_EQ(native.config.dds_naming, derail::dds::Naming::native);
  expect_error("[interfaces]\ndds_naming = \"ROS2\"\n", "interfaces.dds_naming",
               "'ROS2' is not \"native\" or \"ros2\"");
  expect_error("[interfaces]\ndds_naming = 2\n", "interfaces.dds_naming", "");
}

// The file checks (io/files) before the configuration is read.
TEST(MonitorConfig, ConfigurationOthersMayChangeIsRefused) {
  const std::string path = ::testing::TempDir() + "derail_monitor_config_" + std::to_string(::getpid()) + ".toml";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("[prediction]\nenabled = false\n", f);
  std::fclose(f);
  ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  EXPECT_TRUE(load_monitor_config(path).ok);
  ASSERT_EQ(::chmod(path.c_str(), 0664), 0);
  const MonitorConfigResult r = load_monitor_config(path);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, path + ": writable by group or others (mode 0664); remove that with chmod go-w");
  std::remove(path.c_str());
  EXPECT_NE(load_monitor_config("/etc").error.find("/etc: is a directory, not a regular configuration file"),
            std::string::npos);
}

// [track] quality at set-up: with the prediction on, the class must be one the map holds (the
// error names the file, the key, the class and the classes the map holds); with it off, any
// well-formed name, no map needed.
TEST(MonitorConfig, ATrackQualityClassTheMapDoesNotHoldIsAConfigurationError) {
  const std::string path = ::testing::TempDir() + "derail_monitor_quality_" + std::to_string(::getpid()) + ".toml";
  const auto write = [&](const char* text) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs(text, f);
    std::fclose(f);
    ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  };
  write("[track]\nquality = \"line-7-up\"\n");
  const MonitorSetupResult refused = set_up_monitor(path, "");
  ASSERT_FALSE(refused.ok);
  for (const std::string& part :
       {path + ": key 'track.quality': 'line-7-up'", std::string("the built-in curving map"),
        std::string("it holds ideal, german-low, german-high"), std::string("--quality line-7-up=FILE.csv")})
    EXPECT_NE(refused.error.find(part), std::string::npos) << refused.error << "\nlacks: " << part;

  write("[track]\nquality = \"line-7-up\"\n[prediction]\nenabled = false\n");
  const MonitorSetupResult off = set_up_monitor(path, "");
  ASSERT_TRUE(off.ok) << off.error;
  EXPECT_EQ(off.setup.settings.track_quality, quality_name_literal("line-7-up"));

  write("[track]\nquality = \"german-high\"\n");
  const MonitorSetupResult high = set_up_monitor(path, "");
  ASSERT_TRUE(high.ok) << high.error;
  EXPECT_EQ(high.setup.settings.track_quality, quality_name_literal("german-high"));
  std::remove(path.c_str());

  // The defaults: german-low, which the built-in map holds.
  const MonitorSetupResult defaults = set_up_monitor("", "");
  ASSERT_TRUE(defaults.ok) << defaults.error;
  EXPECT_EQ(defaults.setup.settings.track_quality, kDefaultTrackQualityName);
}

// [pair]: the channel, the missing-record limit and the safe state's level; anything else is
// refused naming the key.
TEST(MonitorConfig, PairTakesChannelLimitAndSafeLevelAndRefusesTheRestNamingTheKey) {
  const MonitorConfigResult alone = parse_monitor_config("", "m.toml");
  ASSERT_TRUE(alone.ok) << alone.error;
  EXPECT_EQ(alone.config.pair_channel, "");
  EXPECT_EQ(alone.config.pair.max_missing_periods, 2u);
  EXPECT_EQ(alone.config.pair.safe_level, AlertLevel::warning);

  const MonitorConfigResult b =
      parse_monitor_config("[pair]\nchannel = \"b\"\nmax_missing_ticks = 60\nsafe_level = \"critical\"\n", "m.toml");
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(b.config.pair_channel, "b");
  EXPECT_EQ(b.config.pair.max_missing_periods, 60u);
  EXPECT_EQ(b.config.pair.safe_level, AlertLevel::critical);

  for (const auto& [text, key] :
       std::vector<std::pair<std::string, std::string>>{{"[pair]\nchannel = \"c\"\n", "pair.channel"},
                                                        {"[pair]\nmax_missing_ticks = 61\n", "pair.max_missing_ticks"},
                                                        {"[pair]\nmax_missing_ticks = 0\n", "pair.max_missing_ticks"},
                                                        {"[pair]\nsafe_level = \"normal\"\n", "pair.safe_level"},
                                                        {"[pair]\nsafe_level = \"loud\"\n", "pair.safe_level"},
                                                        {"[pair]\nchannels = \"a\"\n", "pair.channels"}}) {
    const MonitorConfigResult r = parse_monitor_config(text, "m.toml");
    EXPECT_FALSE(r.ok) << text;
    EXPECT_NE(r.error.find("m.toml"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(key), std::string::npos) << r.error << "\nlacks: " << key;
  }
}
