// The safe speed at the map's edges in acceleration: beyond the top row nothing is known, so the
// safe speed stops at the top row's speed; a lifting node stops it at the node below.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "derail/monitor/curving_map.hpp"

namespace derail::monitor {
namespace {

constexpr double kCurvature = 1.0 / 1000.0;  // a node of the standard grid

// A standard grid whose every cell is benign (Y/Q and unloading 0).
std::unique_ptr<CurvingMap> benign_map() {
  auto map = std::make_unique<CurvingMap>();
  EXPECT_TRUE(map->set_grid(CurvingMapGrid::standard()));
  return map;
}

// On an uncanted curve a(V) = V^2 kappa: the speed at which the unbalanced acceleration is a.
double speed_at(double a_mps2) { return std::sqrt(a_mps2 / kCurvature); }

TEST(CurvingMapTopRow, BeyondTheTopRowIsUnsafeSoTheSafeSpeedStopsAtIt) {
  const auto map = benign_map();
  const CurvingMapGrid& g = CurvingMapGrid::standard();
  const double top = g.unbalanced_mps2[g.unbalanced_mps2.size() - 1];
  ASSERT_GT(speed_at(top), 0.0);
  ASSERT_LT(speed_at(top), g.max_speed_mps);  // the grid's maximum speed is beyond the top row here
  const double v = map->safe_speed_mps(kCurvature, 0.0, 0.8, 0.6);
  EXPECT_LE(v, speed_at(top) + 1e-9);
  EXPECT_GT(v, speed_at(top) - 2.0 * g.speed_resolution_mps);
}

TEST(CurvingMapTopRow, ALiftingNodeStopsTheSafeSpeedAtTheNodeBelow) {
  auto map = benign_map();
  const CurvingMapGrid g = CurvingMapGrid::standard();
  std::size_t lift = 0;
  while (g.unbalanced_mps2[lift] < 2.0) ++lift;
  for (std::size_t i = 0; i < g.curvature_per_m.size(); ++i) map->cell(i, lift).wheel_lift = true;
  const double below = speed_at(g.unbalanced_mps2[lift - 1]);
  const double v = map->safe_speed_mps(kCurvature, 0.0, 0.8, 0.6);
  EXPECT_LE(v, below + 1e-9);
  EXPECT_GT(v, below - 5.0 * g.speed_resolution_mps);
}

}  // namespace
}  // namespace derail::monitor
