// Parameter files: a built-in set round-trips through TOML bit for bit; every kind of bad file
// fails with a message naming the file, the key and the reason; a contact table is the built-in
// one of the set's geometry or a table file, each with its hash.
#include "derail/vehicle_data/vehicle_params_toml.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "derail/model/fnv1a.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/model/vehicle_params_fields.hpp"
#include "derail/profiles/contact_table_builder.hpp"
#include "derail/profiles/profile_choice.hpp"
#include "derail/profiles/track_placement.hpp"

using namespace derail;

namespace {
std::string default_toml() {
  return vehicle_data::vehicle_params_to_toml(model::default_high_speed_vehicle(), "default");
}

std::string replace_line(std::string text, const std::string& key, const std::string& new_line) {
  const auto at = text.find("\n" + key + " = ");
  EXPECT_NE(at, std::string::npos) << key;
  const auto end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, new_line);
}

void expect_error(const std::string& text, const std::string& key, const std::string& reason) {
  const vehicle_data::ParamsLoadResult r = vehicle_data::parse_vehicle_params(text, "vehicle.toml");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("vehicle.toml"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("'" + key + "'"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find(reason), std::string::npos) << r.error;
}
// A value outside its plausible range: the file and the message "KEY = VALUE: outside the
// plausible range [MIN, MAX] UNIT", with the range's source.
void expect_implausible(const std::string& text, const std::string& message) {
  const vehicle_data::ParamsLoadResult r = vehicle_data::parse_vehicle_params(text, "vehicle.toml");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("vehicle.toml: " + message), std::string::npos) << r.error;
}
}  // namespace

TEST(VehicleParamsToml, BuiltInSetsRoundTripBitForBit) {
  for (const auto& [name, p] : {std::pair{"default", model::default_high_speed_vehicle()},
                                std::pair{"manchester", model::manchester_benchmark_vehicle()}}) {
    const vehicle_data::ParamsLoadResult r =
        vehicle_data::parse_vehicle_params(vehicle_data::vehicle_params_to_toml(p, name), name);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.params.carbody_mass_kg, p.carbody_mass_kg);
    EXPECT_EQ(r.params.flange_clearance_m, p.flange_clearance_m);
    EXPECT_EQ(r.params.youngs_modulus_Pa, p.youngs_modulus_Pa);
    EXPECT_EQ(r.params.bogie_cg_to_primary_m, p.bogie_cg_to_primary_m);
    EXPECT_EQ(r.params.creep_law, p.creep_law);
    EXPECT_EQ(r.params.lateral_bump_stop.points, p.lateral_bump_stop.points);
    EXPECT_EQ(r.params.lateral_bump_stop.force_N, p.lateral_bump_stop.force_N);
    // Every field, by re-serialising.
    EXPECT_EQ(vehicle_data::vehicle_params_to_toml(r.params, name), vehicle_data::vehicle_params_to_toml(p, name));
  }
}

TEST(VehicleParamsToml, Errors) {
  const std::string good = default_toml();
  ASSERT_TRUE(vehicle_data::parse_vehicle_params(good, "vehicle.toml").ok);
  // Unknown key (a typo of a real one).
  expect_error("carbody_mas_kg = 1.0\n" + good, "carbody_mas_kg", "unknown key");
  // Missing key.
  expect_error(replace_line(good, "wheel_radius_m", "# removed"), "wheel_radius_m", "missing");
  // Wrong type.
  expect_error(replace_line(good, "conicity", "conicity = \"0.05\""), "conicity", "must be a number");
  // Non-physical values.
  expect_implausible(replace_line(good, "carbody_mass_kg", "carbody_mass_kg = -29000.0"),
                     "carbody_mass_kg = -29000: outside the plausible range [1000, 200000] kg");
  expect_implausible(replace_line(good, "primary_cz_Ns_per_m", "primary_cz_Ns_per_m = -1"),
                     "primary_cz_Ns_per_m = -1: outside the plausible range [0, 1000000] Ns/m");
  expect_implausible(replace_line(good, "friction_coefficient", "friction_coefficient = 1.5"),
                     "friction_coefficient = 1.5: outside the plausible range [0.01, 0.8] (");
  expect_implausible(replace_line(good, "poisson_ratio", "poisson_ratio = 0.5"),
                     "poisson_ratio = 0.5: outside the plausible range [0.2, 0.4]");
  expect_error(replace_line(good, "carbody_mass_kg", "carbody_mass_kg = nan"), "carbody_mass_kg",
               "must be a finite number");
  expect_error(replace_line(good, "creep_law", "creep_law = \"fastsim\""), "creep_law", "not \"linear\"");
  expect_error(replace_line(good, "deflection_m", "deflection_m = [0.03, 0.02, 0.05, 0.06, 0.065]"),
               "lateral_bump_stop.deflection_m", "must increase");
  expect_error(replace_line(good, "force_N", "force_N = [1.0]"), "lateral_bump_stop.force_N", "as many entries");
}

TEST(VehicleParamsToml, SyntaxErrorNamesFileAndLine) {
  const vehicle_data::ParamsLoadResult r = vehicle_data::parse_vehicle_params("carbody_mass_kg = = 3\n", "broken.toml");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("broken.toml:1:"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("syntax error"), std::string::npos) << r.error;
}

TEST(VehicleParamsToml, MissingFileIsReported) {
  const vehicle_data::ParamsLoadResult r = vehicle_data::load_vehicle_params_file("/nonexistent/derail/vehicle.toml");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("/nonexistent/derail/vehicle.toml"), std::string::npos) << r.error;
}

TEST(VehicleParamsToml, FileLoads) {
  const std::string path = ::testing::TempDir() + "derail_vehicle_test.toml";
  {
    std::ofstream f(path);
    f << default_toml();
  }
  const vehicle_data::ParamsLoadResult r = vehicle_data::load_vehicle_params_file(path);
  EXPECT_TRUE(r.ok) << r.error;
  std::remove(path.c_str());
}

TEST(VehicleParamsToml, ContactKeysAreCheckedAgainstTheBuiltInTable) {
  const std::string good = default_toml();
  expect_error(replace_line(good, "contact_model", "contact_model = \"cone\""), "contact_model",
               "not \"profile\" or \"conical\"");
  expect_error(replace_line(good, "wheel_profile", "wheel_profile = \"S1002-with-a-name-too-long\""), "wheel_profile",
               "1 to 23 characters");
  expect_error(replace_line(good, "contact_table_hash", "contact_table_hash = \"12ab\""), "contact_table_hash",
               "16 lower-case hexadecimal digits");
  expect_error(replace_line(good, "contact_table_hash", "contact_table_hash = \"0123456789abcdef\""),
               "contact_table_hash", "is not the built-in table's");
  // A track no table is built in for.
  expect_error(replace_line(good, "track_gauge_m", "track_gauge_m = 1.437"), "contact_table", "no built-in table");
}

namespace {
// A table file for gauge 1437 mm (no built-in one), as `derail profile table --out` writes it.
std::string write_table_1437(const std::string& path, std::uint64_t& hash) {
  profiles::TrackParams t;
  t.gauge_m = 1.437;
  t.nominal_radius_m = 0.43;
  const auto placed = profiles::place_wheelset(profiles::choose_wheel_profile("S1002").curve,
                                               profiles::choose_rail_profile("60E1").curve, t);
  profiles::ContactTableOptions o;
  o.y_max_m = 0.010;
  o.y_step_m = 1e-4;
  const profiles::ContactTableBuild b = profiles::build_contact_table(placed.track, o);
  if (!b.ok) return b.error;
  std::vector<std::uint8_t> bytes(model::contact_table_bytes(b.table->row_count));
  if (model::serialize_contact_table(*b.table, bytes) != model::ContactTableStatus::ok) return "serialize";
  hash = model::fnv1a64(std::span(bytes).first(bytes.size() - model::kContactTableTrailerBytes));
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return f ? "" : "write";
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}
}  // namespace

TEST(VehicleParamsToml, ATableFileWithItsHashLoadsAndTheVehicleRunsOnIt) {
  const std::string dir = ::testing::TempDir();
  const std::string table = dir + "derail_gauge_1437.table";
  std::uint64_t hash = 0;
  ASSERT_EQ(write_table_1437(table, hash), "");
  std::string text = replace_line(default_toml(), "track_gauge_m", "track_gauge_m = 1.437");
  text = replace_line(text, "contact_table", "contact_table = \"derail_gauge_1437.table\"");  // relative to the file
  text = replace_line(text, "contact_table_hash", "contact_table_hash = \"" + hex16(hash) + "\"");
  const vehicle_data::ParamsLoadResult r = vehicle_data::parse_vehicle_params(text, dir + "vehicle.toml");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.params.contact_table_hash, hash);
  ASSERT_NE(r.contact_table, nullptr);
  EXPECT_EQ(r.contact_table->table_hash, hash);
  // The loaded table reaches a vehicle only through its constructor: the model keeps no list.
  EXPECT_FALSE(model::VehicleDynamics(r.params).contact_ready());
  model::Vehicle v(r.params, r.contact_table);
  const model::TickOutput& out = v.step(model::TrackInput::uniform(30.0, 0.0, 0.0));
  EXPECT_EQ(out.status & model::kStatusNoContactTable, 0);
  EXPECT_NEAR(out.wheel[0].Q_N, v.dynamics().static_wheel_load_N(), 0.01 * v.dynamics().static_wheel_load_N());

  // The file's hash must be the parameters' one, and the file's track the vehicle's.
  const std::string wrong_hash =
      replace_line(text, "contact_table_hash", "contact_table_hash = \"" + hex16(hash ^ 1u) + "\"");
  const vehicle_data::ParamsLoadResult h = vehicle_data::parse_vehicle_params(wrong_hash, dir + "vehicle.toml");
  ASSERT_FALSE(h.ok);
  EXPECT_NE(h.error.find("key 'contact_table_hash'"), std::string::npos) << h.error;
  EXPECT_NE(h.error.find("is not the hash of"), std::string::npos) << h.error;
  const std::string other_gauge = replace_line(text, "track_gauge_m", "track_gauge_m = 1.436");
  const vehicle_data::ParamsLoadResult g = vehicle_data::parse_vehicle_params(other_gauge, dir + "vehicle.toml");
  ASSERT_FALSE(g.ok);
  EXPECT_NE(g.error.find("key 'contact_table'"), std::string::npos) << g.error;
  EXPECT_NE(g.error.find("built for gauge 1437 mm, the vehicle's 1436 mm"), std::string::npos) << g.error;
  std::remove(table.c_str());
}

// The row of the hardening issue: a carbody mass of 5e-324 kg passes "> 0" but is no vehicle's.
TEST(VehicleParamsToml, ADenormalCarbodyMassIsRefusedNamingTheKeyAndTheRange) {
  expect_implausible(replace_line(default_toml(), "carbody_mass_kg", "carbody_mass_kg = 5e-324"),
                     "carbody_mass_kg = 5e-324: outside the plausible range [1000, 200000] kg");
  expect_implausible(replace_line(default_toml(), "carbody_mass_kg", "carbody_mass_kg = 0"),
                     "carbody_mass_kg = 0: outside the plausible range");
  expect_implausible(replace_line(default_toml(), "youngs_modulus_Pa", "youngs_modulus_Pa = 2.1e6"),
                     "youngs_modulus_Pa = 2100000: outside the plausible range [150000000000, 250000000000] Pa");
  expect_implausible(replace_line(default_toml(), "wheel_radius_m", "wheel_radius_m = 4.3"),
                     "wheel_radius_m = 4.3: outside the plausible range [0.15, 0.7] m");
  // The bump stop's table too.
  const vehicle_data::ParamsLoadResult r = vehicle_data::parse_vehicle_params(
      replace_line(default_toml(), "force_N", "force_N = [600.0, 3730.0, 11580.0, 29200.0, 2.3e12]"), "vehicle.toml");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("lateral_bump_stop.force_N: outside the plausible range"), std::string::npos) << r.error;
}

// Every built-in set and every soft/hard variant of the source paper lies in the plausible ranges,
// and so do their TOML copies.
TEST(VehicleParamsToml, EveryBuiltInSetAndVariantIsPlausible) {
  for (const model::VehicleParams& base :
       {model::default_high_speed_vehicle(), model::manchester_benchmark_vehicle()}) {
    EXPECT_EQ(vehicle_data::implausible_param_message(base), "");
    for (const auto p : {model::VariedParameter::Kpz, model::VariedParameter::Kpy, model::VariedParameter::Csz,
                         model::VariedParameter::Csy}) {
      for (const auto st : {model::Stiffness::soft, model::Stiffness::hard}) {
        model::VehicleParams v = base;
        model::apply_variant(v, p, st);
        EXPECT_EQ(vehicle_data::implausible_param_message(v), "") << model::to_string(p) << "=" << model::to_string(st);
        EXPECT_TRUE(vehicle_data::parse_vehicle_params(vehicle_data::vehicle_params_to_toml(v, "v"), "v").ok);
      }
    }
  }
  // The table itself: each range is a range, and its message names its key.
  for (const model::ParamField& f : model::kParamFields) {
    EXPECT_LT(f.min, f.max) << f.key;
    EXPECT_EQ(std::string(f.refusal).rfind(std::string(f.key) + ": outside the plausible range [", 0), 0u) << f.refusal;
    EXPECT_NE(std::string(f.source), "") << f.key;
  }
}
