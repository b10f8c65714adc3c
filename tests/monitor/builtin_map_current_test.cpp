// The committed built-in curving map is what `derail map build` makes today: built from this model
// and the default vehicle (the map's identity hash, which covers the model's own fingerprint), on
// the standard grid and transition, with the builder's default track quality classes. When the
// model, the vehicle or the classes change, this fails and names the command that regenerates it.
#include <gtest/gtest.h>

#include <cstring>

#include "derail/monitor/curving_map_format.hpp"
#include "derail/monitor/curving_map_identity.hpp"
#include "derail/monitor/track_follower.hpp"
#include "derail/tools/curving_map_builder.hpp"
#include "derail/tools/map_build_command.hpp"
#include "derail/vehicle_data/vehicle_choice.hpp"
#include "support/builtin_map.hpp"

namespace derail::monitor {
namespace {

constexpr const char* kRegenerate = "regenerate it with scripts/regenerate-builtin-map.sh and commit the map";

// The classes the builder uses by default (tools::MapBuildOptions).
std::vector<TrackQualityClass> default_classes() {
  using tools::MapBuildOptions;
  return {tools::spectrum_quality_class(track::Spectrum::german_low, MapBuildOptions::kDefaultQualitySeed,
                                        MapBuildOptions::kDefaultQualitySeeds)
              .definition,
          tools::spectrum_quality_class(track::Spectrum::german_high, MapBuildOptions::kDefaultQualitySeed,
                                        MapBuildOptions::kDefaultQualitySeeds)
              .definition};
}

TEST(BuiltinMapCurrent, TheCommittedMapHoldsTheBuildersDefaultClasses) {
  const CurvingMap& m = test::builtin_curving_map();
  const std::vector<TrackQualityClass> expected = default_classes();
  ASSERT_EQ(m.quality_count(), expected.size()) << kRegenerate;
  for (std::size_t q = 0; q < expected.size(); ++q) {
    const TrackQualityClass& a = m.quality_class(q);
    const TrackQualityClass& e = expected[q];
    EXPECT_EQ(a.code, e.code) << kRegenerate;
    EXPECT_EQ(a.name, e.name) << kRegenerate;
    EXPECT_EQ(a.first_seed, e.first_seed) << kRegenerate;
    EXPECT_EQ(a.seeds, e.seeds) << kRegenerate;
    EXPECT_EQ(a.sections_per_run, e.sections_per_run) << kRegenerate;
    for (double QualityStatistics::*s : kQualityStatisticsSettings)
      EXPECT_EQ(a.statistics.*s, e.statistics.*s) << kRegenerate;
  }
}

TEST(BuiltinMapCurrent, TheCommittedMapWasBuiltFromThisModelVehicleGridAndTransition) {
  const vehicle_data::VehicleChoiceResult v = vehicle_data::resolve_vehicle({});
  ASSERT_TRUE(v.ok) << v.error;
  CurvingMapGrid grid = CurvingMapGrid::standard();
  grid.transition_m = TrackFollowerConfig{}.transition_m;
  CurvingMap expected(grid);
  for (const TrackQualityClass& c : default_classes()) ASSERT_TRUE(expected.add_quality_class(c));
  MapHeader header;
  CurvingMap parsed;
  ASSERT_EQ(parse_curving_map(builtin::kCurvingMap, builtin::kCurvingMap_size, parsed, header), FormatStatus::ok);
  EXPECT_EQ(header.inputs_hash, curving_map_inputs_hash(v.params, expected))
      << "the built-in map was built from another model, vehicle, grid, transition or classes: " << kRegenerate;
}

}  // namespace
}  // namespace derail::monitor
