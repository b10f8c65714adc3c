// The built-in vehicles' contact geometries compiled into the model (model/builtin, generated at
// build time) are the builder's tables of their specs (builtin_contact_geometries.hpp), bit for
// bit: the table built here from the S1002 and 60E1 definitions hashes to the compiled table_hash
// and derives to the compiled rows; each is 601 rows (+-15 mm at 0.05 mm) of constant data.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "derail/model/builtin_contact_geometries.hpp"
#include "derail/model/builtin_contact_lookup.hpp"
#include "derail/model/fnv1a.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/profiles/contact_table_builder.hpp"
#include "derail/profiles/profile_choice.hpp"
#include "derail/profiles/track_placement.hpp"

using namespace derail;

TEST(BuiltinContactGeometry, CompiledTablesAreTheBuildersOutputBitForBit) {
  const auto compiled = model::builtin_contact_geometries();
  ASSERT_EQ(compiled.size(), model::kBuiltinContactSpecs.size());
  for (std::size_t i = 0; i < compiled.size(); ++i) {
    const model::BuiltinContactSpec& spec = model::kBuiltinContactSpecs[i];
    profiles::TrackParams p;
    p.rail_inclination = spec.rail_inclination;
    p.gauge_m = spec.gauge_m;
    p.gauge_depth_m = spec.gauge_depth_m;
    p.flange_back_spacing_m = spec.flange_back_spacing_m;
    p.nominal_radius_m = spec.nominal_radius_m;
    const auto placed = profiles::place_wheelset(profiles::choose_wheel_profile(spec.wheel_profile).curve,
                                                 profiles::choose_rail_profile(spec.rail_profile).curve, p);
    ASSERT_TRUE(placed.ok) << placed.error;
    profiles::ContactTableOptions o;
    o.y_max_m = spec.y_max_m;
    o.y_step_m = spec.y_step_m;
    o.search.two_point_gap_m = spec.two_point_gap_m;
    const profiles::ContactTableBuild built = profiles::build_contact_table(placed.track, o);
    ASSERT_TRUE(built.ok) << built.error;
    std::vector<std::uint8_t> bytes(model::contact_table_bytes(built.table->row_count));
    ASSERT_EQ(model::serialize_contact_table(*built.table, bytes), model::ContactTableStatus::ok);
    const std::uint64_t hash = model::fnv1a64(std::span(bytes).first(bytes.size() - model::kContactTableTrailerBytes));
    std::vector<model::ContactGeometryRow> rows(static_cast<std::size_t>(built.table->row_count));
    const model::ContactGeometry fresh = model::derive_contact_geometry(*built.table, hash, rows);

    const model::ContactGeometry& g = compiled[i];
    EXPECT_EQ(g.table_hash, hash);
    EXPECT_EQ(g.row_count, 601);
    EXPECT_EQ(g.first_index, -300);
    EXPECT_EQ(g.y_step_m, spec.y_step_m);
    EXPECT_TRUE(g.mirrored);
    EXPECT_EQ(g.centre_approach_scale, fresh.centre_approach_scale);
    EXPECT_EQ(std::memcmp(&g.params, &fresh.params, sizeof g.params), 0);
    ASSERT_EQ(g.row_count, fresh.row_count);
    for (int r = 0; r < g.row_count; ++r)
      ASSERT_EQ(std::memcmp(&g.rows[r], &fresh.rows[r], sizeof(model::ContactGeometryRow)), 0) << "row " << r;
    RecordProperty("constant_bytes_" + std::to_string(i), std::to_string(g.row_span().size_bytes()));
  }
}

TEST(BuiltinContactGeometry, EachBuiltInParameterSetFindsItsTable) {
  for (const model::VehicleParams& p : {model::default_high_speed_vehicle(), model::manchester_benchmark_vehicle()}) {
    const model::ContactGeometry* g = model::find_builtin_contact_geometry(p.contact_table_hash);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->params.nominal_radius_m, p.wheel_radius_m);
    EXPECT_EQ(g->params.gauge_m, p.track_gauge_m);
    EXPECT_STREQ(g->wheel_profile.data(), p.wheel_profile.data());
  }
}
