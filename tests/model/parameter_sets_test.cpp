// Built-in parameter sets and variants.
#include "derail/model/parameter_sets.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string_view>
#include <utility>

#include "derail/model/physical_constants.hpp"
#include "derail/model/suspension_topology.hpp"
#include "derail/model/vehicle_dynamics.hpp"
#include "derail/model/vehicle_params_fields.hpp"

using namespace derail::model;

TEST(ParameterSets, PaperVariantValues) {
  EXPECT_EQ(variant_value(VariedParameter::Kpz, Stiffness::soft), 50e3);
  EXPECT_EQ(variant_value(VariedParameter::Kpz, Stiffness::hard), 500e3);
  EXPECT_EQ(variant_value(VariedParameter::Csz, Stiffness::soft), 10e3);
  EXPECT_EQ(variant_value(VariedParameter::Csz, Stiffness::hard), 300e3);
  for (auto v : {VariedParameter::Kpy, VariedParameter::Csy}) {
    EXPECT_LT(variant_value(v, Stiffness::soft), variant_value(v, Stiffness::hard));
  }
}

TEST(ParameterSets, ApplyVariantChangesOnlyItsField) {
  const VehicleParams base = default_high_speed_vehicle();
  VehicleParams p = base;
  apply_variant(p, VariedParameter::Csy, Stiffness::hard);
  EXPECT_EQ(p.secondary_cy_Ns_per_m, 200e3);
  p.secondary_cy_Ns_per_m = base.secondary_cy_Ns_per_m;
  EXPECT_EQ(std::memcmp(&p, &base, sizeof p), 0);
}

TEST(ParameterSets, StaticWheelLoadIsAnEighthOfTheWeightWithin1e12) {
  const VehicleParams p = default_high_speed_vehicle();
  const VehicleDynamics d(p);
  const double weight = (29000.0 + 2 * 2430.0 + 4 * 1744.0) * kGravity_mps2;
  EXPECT_NEAR(d.static_wheel_load_N(), weight / 8.0, 1e-12 * weight);
}

TEST(ParameterSets, TopologyMirrorsLeftAndRightByIndex) {
  const SuspensionTopology t = SuspensionTopology::build(default_high_speed_vehicle());
  for (std::size_t i = 0; i < t.springs.size(); i += 2) {
    EXPECT_EQ(t.springs[i].r_parent.y, -t.springs[i + 1].r_parent.y);
    EXPECT_EQ(t.springs[i].r_child.y, -t.springs[i + 1].r_child.y);
    EXPECT_EQ(t.springs[i].r_parent.x, t.springs[i + 1].r_parent.x);
  }
  // CG heights: 0.43 + 0.20 + 0.42 + 0.75 = 1.80 m for the carbody.
  EXPECT_NEAR(t.body_height_m[0], 1.80, 1e-12);
  EXPECT_NEAR(t.body_x_m[3], 7.85 + 1.25, 1e-12);
  EXPECT_NEAR(t.body_x_m[6], -7.85 - 1.25, 1e-12);
}

TEST(ParameterSets, BumpStopFollowsTheTableAndIsOdd) {
  const BumpStop b = default_high_speed_vehicle().lateral_bump_stop;
  EXPECT_EQ(bump_stop_force_N(b, 0.020), 0.0);
  EXPECT_NEAR(bump_stop_force_N(b, 0.030), 600.0, 1e-9);
  EXPECT_NEAR(bump_stop_force_N(b, 0.045), 0.5 * (3730.0 + 11580.0), 1e-9);
  EXPECT_NEAR(bump_stop_force_N(b, -0.045), -0.5 * (3730.0 + 11580.0), 1e-9);
  // Beyond the table: the last segment's slope (200.8 kN over 5 mm).
  EXPECT_NEAR(bump_stop_force_N(b, 0.066), 230000.0 + (230000.0 - 29200.0) / 0.005 * 0.001, 1e-6);
}

// Each varied parameter's name is its enumerator's and parses back to it (the names --vary
// accepts), four distinct names.
TEST(ParameterSets, VariedParameterNamesParseBackToTheirEnumerator) {
  const std::pair<VariedParameter, std::string_view> names[] = {{VariedParameter::Kpz, "Kpz"},
                                                                {VariedParameter::Kpy, "Kpy"},
                                                                {VariedParameter::Csz, "Csz"},
                                                                {VariedParameter::Csy, "Csy"}};
  for (const auto& [p, name] : names) {
    EXPECT_EQ(std::string_view(to_string(p)), name);
    EXPECT_EQ(parse_varied_parameter(to_string(p)), p) << name;
  }
  // A value outside the enumeration (the enum's int can hold one) is named, not a null pointer.
  EXPECT_STREQ(to_string(static_cast<VariedParameter>(4)), "?");
  EXPECT_EQ(parse_varied_parameter("?"), std::nullopt);
  for (auto s : {Stiffness::soft, Stiffness::hard}) EXPECT_EQ(parse_stiffness(to_string(s)), s);
}

// A value outside the enumeration varies nothing: no value, and apply_variant leaves the set as it is.
TEST(ParameterSets, AVariedParameterOutsideTheEnumerationChangesNothing) {
  const auto none = static_cast<VariedParameter>(4);
  EXPECT_EQ(variant_value(none, Stiffness::soft), 0.0);
  const VehicleParams base = default_high_speed_vehicle();
  VehicleParams p = base;
  apply_variant(p, none, Stiffness::hard);
  EXPECT_EQ(std::memcmp(&p, &base, sizeof p), 0);
}

// A bump stop no parameter file can give (a negative free gap, more points than it holds) is
// refused naming its key, as the vehicle file reader and the settings block refuse it.
TEST(ParameterSets, AnImplausibleBumpStopGapOrPointCountIsRefusedNamingTheKey) {
  VehicleParams p = default_high_speed_vehicle();
  ASSERT_FALSE(find_implausible_param(p));
  p.lateral_bump_stop.free_gap_m = -0.001;
  EXPECT_STREQ(find_implausible_param(p).key, "lateral_bump_stop.free_gap_m");
  p = default_high_speed_vehicle();
  p.lateral_bump_stop.points = BumpStop::kMaxPoints + 1;
  EXPECT_STREQ(find_implausible_param(p).key, "lateral_bump_stop.points");
  p.lateral_bump_stop.points = -1;
  EXPECT_STREQ(find_implausible_param(p).key, "lateral_bump_stop.points");
}
