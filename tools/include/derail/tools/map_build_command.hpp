#pragma once
// `derail map build`: the curving map of a vehicle, built ahead of time and written as a map file
// (curving_map_format.hpp) whole or not at all. The vehicle and the curve transition come from a
// monitor configuration (--config: exactly what the monitor will check the map against) or from
// --vehicle/--set/--creep and --transition-m.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "derail/vehicle_data/vehicle_choice.hpp"

namespace derail::tools {

struct MapBuildOptions {
  std::string config;  // a monitor configuration; "" = the options below
  vehicle_data::VehicleChoice vehicle;
  double transition_m = 100.0;    // the track follower's default
  std::string grid = "standard";  // standard | reduced
  // Track quality classes the map holds besides the steady values: german-low, german-high, or
  // NAME=FILE.csv (a measured irregularity, codes 16, 17, ... in the order given); "ideal" alone:
  // none. The built-in map holds the two German classes.
  std::vector<std::string> quality{"german-low", "german-high"};
  std::uint64_t quality_seed = kDefaultQualitySeed;           // first seed of the generated classes
  std::uint32_t quality_seeds = kDefaultQualitySeeds;         // generated tracks per class
  static constexpr std::uint64_t kDefaultQualitySeed = 1001;  // tests and studies use 1 ... 1000
  static constexpr std::uint32_t kDefaultQualitySeeds = 16;
  int threads = 0;  // 0: all cores
  std::string out;
  bool quiet = false;  // no summary line, no progress
};

int run_map_build_command(const MapBuildOptions& o, std::FILE* out, std::FILE* err);

}  // namespace derail::tools
