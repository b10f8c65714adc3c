// The settings block (settings_block.hpp): what the host's configuration reader resolves reaches an
// image without a TOML parser unchanged; a damaged or invalid block is refused with its reason; the
// image's built-in settings are those of an empty configuration; `derail config export` writes it.
#include "derail/monitor/settings_block.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include "derail/linux_port/config_export_command.hpp"
#include "derail/linux_port/monitor_config.hpp"
#include "derail/model/vehicle_params_fields.hpp"
#include "derail/model/vehicle_params_hash.hpp"

using namespace derail;
using namespace derail::monitor;

namespace {

std::vector<std::uint8_t> bytes_of(const SettingsBlock& b) {
  std::vector<std::uint8_t> out(settings_block_size());
  EXPECT_EQ(serialise_settings_block(b, out.data(), out.size()), out.size());
  return out;
}

std::uint64_t vehicle_hash(const model::VehicleParams& p) {
  model::Fnv1a h;
  model::hash_vehicle_params(h, p);
  return h.h;
}

// Every setting of two blocks equal (the vehicle by its canonical hash).
void expect_same(const SettingsBlock& a, const SettingsBlock& b) {
  EXPECT_EQ(a.prediction, b.prediction);
  EXPECT_EQ(vehicle_hash(a.settings.vehicle), vehicle_hash(b.settings.vehicle));
  EXPECT_EQ(a.settings.prediction.caution_dq, b.settings.prediction.caution_dq);
  EXPECT_EQ(a.settings.prediction.caution_unloading, b.settings.prediction.caution_unloading);
  EXPECT_EQ(a.settings.inputs.speed_stale_s, b.settings.inputs.speed_stale_s);
  EXPECT_EQ(a.settings.inputs.geometry_stale_s, b.settings.inputs.geometry_stale_s);
  EXPECT_EQ(a.settings.inputs.untrusted_after_s, b.settings.inputs.untrusted_after_s);
  EXPECT_EQ(a.settings.track.transition_m, b.settings.track.transition_m);
  EXPECT_EQ(a.settings.track_quality, b.settings.track_quality);
  EXPECT_EQ(a.settings.processing.mode, b.settings.processing.mode);
  EXPECT_EQ(a.settings.processing.window_m, b.settings.processing.window_m);
  EXPECT_EQ(a.settings.processing.min_duration_s, b.settings.processing.min_duration_s);
  const AlertThresholds& x = a.settings.alerts;
  const AlertThresholds& y = b.settings.alerts;
  EXPECT_EQ(x.caution_dq, y.caution_dq);
  EXPECT_EQ(x.warning_dq, y.warning_dq);
  EXPECT_EQ(x.critical_dq, y.critical_dq);
  EXPECT_EQ(x.flange_angle_deg, y.flange_angle_deg);
  EXPECT_EQ(x.friction, y.friction);
  EXPECT_EQ(x.clear_margin, y.clear_margin);
  EXPECT_EQ(x.hold_s, y.hold_s);
  EXPECT_EQ(x.unloading_caution, y.unloading_caution);
  EXPECT_EQ(x.unloading_warning, y.unloading_warning);
}

SettingsBlock from_config(const std::string& toml) {
  const linux_port::MonitorConfigResult c = linux_port::parse_monitor_config(toml, "test.toml");
  EXPECT_TRUE(c.ok) << c.error;
  const linux_port::MonitorSettingsResult s = linux_port::resolve_settings(c.config);
  EXPECT_TRUE(s.ok) << s.error;
  SettingsBlock b;
  b.settings = s.settings;
  b.prediction = c.config.prediction;
  return b;
}

}  // namespace

TEST(SettingsBlock, BuiltInSettingsAreThoseOfAnEmptyConfiguration) {
  const SettingsBlock resolved = from_config("");
  expect_same(default_settings_block(), resolved);
  EXPECT_EQ(bytes_of(default_settings_block()), bytes_of(resolved));
}

TEST(SettingsBlock, EverySettingSurvivesTheBytes) {
  const SettingsBlock sent = from_config(
      "[vehicle]\nset = \"manchester\"\nvariants = [\"Kpz=hard\"]\ncreep = \"linear\"\n"
      "[processing]\nmode = \"duration\"\nmin_duration_s = 0.1\n"
      "[alerts]\ncaution_dq = 0.6\nflange_angle_deg = 65\nfriction = 0.3\nhold_s = 2.0\n"
      "[inputs]\nspeed_stale_s = 0.2\n[track]\ntransition_m = 80.0\nquality = \"line-7-up\"\n"
      "[prediction]\nenabled = false\n");
  EXPECT_EQ(sent.settings.track_quality, quality_name_literal("line-7-up"));
  const std::vector<std::uint8_t> bytes = bytes_of(sent);
  SettingsBlock got;
  const SettingsParse p = parse_settings_block(bytes.data(), bytes.size(), got);
  ASSERT_TRUE(p.ok()) << to_string(p.status) << " " << p.invalid;
  expect_same(sent, got);
  EXPECT_FALSE(got.prediction);
  EXPECT_EQ(got.settings.vehicle.creep_law, model::CreepLaw::linear);
  EXPECT_EQ(bytes_of(got), bytes);
}

TEST(SettingsBlock, AnyFlippedPayloadByteIsRefusedAsDamaged) {
  const std::vector<std::uint8_t> good = bytes_of(default_settings_block());
  for (std::size_t i = kSettingsHeaderBytes; i < good.size(); ++i) {
    std::vector<std::uint8_t> bad = good;
    bad[i] ^= 0x10;
    SettingsBlock got;
    const SettingsParse p = parse_settings_block(bad.data(), bad.size(), got);
    ASSERT_EQ(p.status, FormatStatus::content_hash_mismatch) << "byte " << i;
    EXPECT_NE(p.content_hash, p.payload_hash);
  }
}

TEST(SettingsBlock, HeaderDamageAndLengthAreRefused) {
  const std::vector<std::uint8_t> good = bytes_of(default_settings_block());
  SettingsBlock got;
  std::vector<std::uint8_t> bad = good;
  bad[0] = 'X';
  EXPECT_EQ(parse_settings_block(bad.data(), bad.size(), got).status, FormatStatus::bad_magic);
  bad = good;
  bad[8] = 9;  // version
  EXPECT_EQ(parse_settings_block(bad.data(), bad.size(), got).status, FormatStatus::unsupported_version);
  EXPECT_EQ(parse_settings_block(good.data(), good.size() - 1, got).status, FormatStatus::truncated);
  EXPECT_EQ(parse_settings_block(good.data(), 10, got).status, FormatStatus::truncated);
  bad = good;
  bad.push_back(0);
  EXPECT_EQ(parse_settings_block(bad.data(), bad.size(), got).status, FormatStatus::trailing_bytes);
  EXPECT_EQ(parse_settings_block(nullptr, 0, got).status, FormatStatus::truncated);
}

TEST(SettingsBlock, ValuesNoConfigurationCanHaveAreRefused) {
  SettingsBlock b = default_settings_block();
  b.settings.alerts.warning_dq = 0.5;  // below caution
  std::vector<std::uint8_t> bytes = bytes_of(b);
  SettingsBlock got;
  SettingsParse p = parse_settings_block(bytes.data(), bytes.size(), got);
  EXPECT_EQ(p.status, FormatStatus::invalid_value);
  EXPECT_NE(std::string(p.invalid).find("warning_dq"), std::string::npos) << p.invalid;

  b = default_settings_block();
  b.settings.vehicle.conicity = std::numeric_limits<double>::quiet_NaN();
  bytes = bytes_of(b);
  EXPECT_EQ(parse_settings_block(bytes.data(), bytes.size(), got).status, FormatStatus::invalid_value);

  b = default_settings_block();
  b.settings.processing.mode = static_cast<DqProcessing>(7);
  bytes = bytes_of(b);
  p = parse_settings_block(bytes.data(), bytes.size(), got);
  EXPECT_EQ(p.status, FormatStatus::invalid_value);
  // A refused block leaves the built-in settings.
  expect_same(got, default_settings_block());
}

// The exported block with the carbody mass (the payload's first vehicle value, after the flags)
// patched and the content hash recomputed, as an attacker with the format would: finite, so the
// old parser took it. Each is refused naming the key and the plausible range.
std::vector<std::uint8_t> with_carbody_mass(double mass_kg) {
  std::vector<std::uint8_t> bytes = bytes_of(default_settings_block());
  std::uint64_t bits = 0;
  std::memcpy(&bits, &mass_kg, sizeof bits);
  for (int i = 0; i < 8; ++i)
    bytes[kSettingsHeaderBytes + 4 + static_cast<unsigned>(i)] = static_cast<std::uint8_t>(bits >> (8 * i));
  model::Fnv1a h;
  h.add(bytes.data() + kSettingsHeaderBytes, bytes.size() - kSettingsHeaderBytes);
  for (int i = 0; i < 8; ++i) bytes[24 + static_cast<unsigned>(i)] = static_cast<std::uint8_t>(h.h >> (8 * i));
  return bytes;
}

TEST(SettingsBlock, APatchedImplausibleCarbodyMassIsRefusedNamingTheKey) {
  SettingsBlock got;
  // The control: the patch itself, with a plausible mass, is taken.
  std::vector<std::uint8_t> bytes = with_carbody_mass(30000.0);
  ASSERT_TRUE(parse_settings_block(bytes.data(), bytes.size(), got).ok());
  EXPECT_EQ(got.settings.vehicle.carbody_mass_kg, 30000.0);
  for (const double mass : {0.0, -29000.0, 5e-324, 1e9}) {
    bytes = with_carbody_mass(mass);
    const SettingsParse p = parse_settings_block(bytes.data(), bytes.size(), got);
    EXPECT_EQ(p.status, FormatStatus::invalid_value) << mass;
    EXPECT_STREQ(p.invalid, "carbody_mass_kg: outside the plausible range [1000, 200000] kg") << mass;
    expect_same(got, default_settings_block());
  }
  // Every other vehicle value of the table likewise: each one just outside its range.
  for (const model::ParamField& f : model::kParamFields) {
    SettingsBlock b = default_settings_block();
    b.settings.vehicle.*f.member = f.max * 2.0 + 1.0;
    bytes = bytes_of(b);
    const SettingsParse p = parse_settings_block(bytes.data(), bytes.size(), got);
    EXPECT_EQ(p.status, FormatStatus::invalid_value) << f.key;
    EXPECT_EQ(std::string(p.invalid), f.refusal);
  }
}

TEST(SettingsBlock, ConfigExportWritesTheBlockAndSaysWhereTheMapComesFrom) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "derail_settings_block_test";
  std::filesystem::create_directories(dir);
  const std::string config = (dir / "monitor.toml").string();
  std::ofstream(config) << "[alerts]\ncaution_dq = 0.6\n[prediction]\nenabled = false\n";
  const std::string out = (dir / "monitor.settings").string();
  std::FILE* text = std::tmpfile();
  ASSERT_EQ(linux_port::run_config_export_command({config, "", out}, text, stderr), 0);
  std::rewind(text);
  char line[128] = {};
  ASSERT_NE(std::fgets(line, sizeof line, text), nullptr);
  EXPECT_EQ(std::string(line).rfind("settings_hash=", 0), 0U) << line;
  ASSERT_NE(std::fgets(line, sizeof line, text), nullptr);
  EXPECT_STREQ(line, "prediction=off\n");
  std::fclose(text);

  std::ifstream in(out, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SettingsBlock got;
  ASSERT_TRUE(parse_settings_block(bytes.data(), bytes.size(), got).ok());
  EXPECT_FALSE(got.prediction);
  EXPECT_EQ(got.settings.alerts.caution_dq, 0.6);
  EXPECT_EQ(got.settings.prediction.caution_dq, 0.6);

  // What `derail replay` refuses is refused here, with its status.
  std::ofstream(config) << "[alerts]\ncaution_dq = -1\n";
  EXPECT_EQ(linux_port::run_config_export_command({config, "", out}, stdout, stderr), 2);
  std::filesystem::remove_all(dir);
}

// [track] quality goes into the block; with the prediction on, only a class the map holds (the
// same set-up check as `derail replay`'s, so the image never gets a class its map lacks).
TEST(SettingsBlock, ConfigExportCarriesTheTrackQualityClassTheMapHolds) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "derail_settings_block_quality_test";
  std::filesystem::create_directories(dir);
  const std::string config = (dir / "monitor.toml").string();
  const std::string out = (dir / "monitor.settings").string();
  std::ofstream(config) << "[track]\nquality = \"german-high\"\n";
  std::FILE* text = std::tmpfile();
  ASSERT_EQ(linux_port::run_config_export_command({config, "", out}, text, stderr), 0);
  std::fclose(text);
  {
    std::ifstream in(out, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SettingsBlock got;
    ASSERT_TRUE(parse_settings_block(bytes.data(), bytes.size(), got).ok());
    EXPECT_EQ(got.settings.track_quality, quality_name_literal("german-high"));
  }
  std::ofstream(config) << "[track]\nquality = \"line-7-up\"\n";  // the built-in map holds no such class
  std::FILE* err = std::tmpfile();
  EXPECT_EQ(linux_port::run_config_export_command({config, "", out}, stdout, err), 2);
  std::rewind(err);
  char line[1024] = {};
  ASSERT_NE(std::fgets(line, sizeof line, err), nullptr);
  EXPECT_NE(std::string(line).find("track.quality"), std::string::npos) << line;
  EXPECT_NE(std::string(line).find("line-7-up"), std::string::npos) << line;
  std::fclose(err);
  std::filesystem::remove_all(dir);
}

// The content hash recomputed after a patch, as a writer with the format would.
void rehash(std::vector<std::uint8_t>& bytes) {
  model::Fnv1a h;
  h.add(bytes.data() + kSettingsHeaderBytes, bytes.size() - kSettingsHeaderBytes);
  for (int i = 0; i < 8; ++i) bytes[24 + static_cast<unsigned>(i)] = static_cast<std::uint8_t>(h.h >> (8 * i));
}

// The track quality class travels as its name (a map names measured classes): a name the writer
// could not have taken from a configuration is refused, naming the key.
TEST(SettingsBlock, ATrackQualityNameNoConfigurationCanHoldIsRefusedNamingTheKey) {
  SettingsBlock b = default_settings_block();
  EXPECT_EQ(b.settings.track_quality, kDefaultTrackQualityName);
  b.settings.track_quality = quality_name_literal("german-high");
  const std::vector<std::uint8_t> good = bytes_of(b);
  SettingsBlock got;
  ASSERT_TRUE(parse_settings_block(good.data(), good.size(), got).ok());
  EXPECT_EQ(got.settings.track_quality, quality_name_literal("german-high"));
  // Where the name lies: the bytes that differ from the default block's.
  const std::vector<std::uint8_t> base = bytes_of(default_settings_block());
  std::size_t first = 0;
  for (std::size_t i = kSettingsHeaderBytes; i < good.size() && first == 0; ++i)
    if (good[i] != base[i]) first = i;
  ASSERT_NE(first, 0U);
  const std::size_t name_at = first - std::string_view("german-").size();  // both names begin "german-"
  for (const auto& [patch, what] : {std::pair<std::string, const char*>{std::string(16, '\0'), "empty"},
                                    {std::string("a b") + std::string(13, '\0'), "a space"},
                                    {std::string(16, 'x'), "no NUL"}}) {
    std::vector<std::uint8_t> bad = good;
    for (std::size_t i = 0; i < patch.size(); ++i) bad[name_at + i] = static_cast<std::uint8_t>(patch[i]);
    rehash(bad);
    const SettingsParse p = parse_settings_block(bad.data(), bad.size(), got);
    EXPECT_EQ(p.status, FormatStatus::invalid_value) << what;
    EXPECT_NE(std::string(p.invalid).find("track.quality"), std::string::npos) << what << ": " << p.invalid;
    EXPECT_EQ(got.settings.track_quality, kDefaultTrackQualityName) << what;  // left at the defaults
  }
}

TEST(SettingsBlock, WhatTheWriterNeverWritesIsRefusedNotDropped) {
  // Each was taken and then lost on the way back out (a fuzz finding: the block re-serialised to
  // other bytes): a reserved header word that is not 0, and a value under an unset option.
  SettingsBlock got;
  std::vector<std::uint8_t> bytes = bytes_of(default_settings_block());
  bytes[12] = 0x2B;  // the reserved word after the version (outside the hashed payload)
  EXPECT_EQ(parse_settings_block(bytes.data(), bytes.size(), got).status, FormatStatus::bad_header);

  SettingsBlock b = default_settings_block();
  ASSERT_FALSE(b.settings.alerts.friction.has_value());
  const std::vector<std::uint8_t> unset = bytes_of(b);
  b.settings.alerts.flange_angle_deg = 70.0;  // Nadal takes both
  b.settings.alerts.friction = 0.4;
  const std::vector<std::uint8_t> set = bytes_of(b);
  // The byte that says friction is set (the last optional) cleared, the value kept.
  std::size_t flag = 0;
  for (std::size_t i = kSettingsHeaderBytes; i < set.size(); ++i) {
    if (set[i] == 1 && unset[i] == 0) flag = i;
  }
  ASSERT_NE(flag, 0U);
  bytes = set;
  bytes[flag] = 0;
  rehash(bytes);
  const SettingsParse p = parse_settings_block(bytes.data(), bytes.size(), got);
  EXPECT_EQ(p.status, FormatStatus::invalid_value);
  EXPECT_NE(std::string(p.invalid).find("unset option"), std::string::npos) << p.invalid;
  // The control: both blocks as written are taken.
  EXPECT_TRUE(parse_settings_block(set.data(), set.size(), got).ok());
  EXPECT_TRUE(parse_settings_block(unset.data(), unset.size(), got).ok());
}

// A staleness limit of 0 (no configuration can give one: the reader refuses it) is refused naming
// the inputs' limits, for each of the three.
TEST(SettingsBlock, AZeroStalenessLimitIsRefused) {
  for (double InputLimits::*limit :
       {&InputLimits::speed_stale_s, &InputLimits::geometry_stale_s, &InputLimits::untrusted_after_s}) {
    SettingsBlock b = default_settings_block();
    b.settings.inputs.*limit = 0.0;
    const std::vector<std::uint8_t> bytes = bytes_of(b);
    SettingsBlock got;
    const SettingsParse p = parse_settings_block(bytes.data(), bytes.size(), got);
    EXPECT_EQ(p.status, FormatStatus::invalid_value);
    EXPECT_NE(std::string(p.invalid).find("staleness"), std::string::npos) << p.invalid;
  }
}
