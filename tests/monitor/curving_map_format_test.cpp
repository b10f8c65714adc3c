// A curving map file is taken only as its writer writes it: the built-in map's bytes, patched and
// rehashed as a writer with the format would, are refused where the writer never writes such a
// thing (fuzz findings: each was taken, then a NaN read as "below caution" or the bits dropped).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "derail/model/fnv1a.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/monitor/builtin_curving_map.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/curving_map_format.hpp"
#include "support/builtin_map.hpp"

namespace derail::monitor {
namespace {

std::vector<std::uint8_t> builtin_bytes() {
  return {builtin::kCurvingMap, builtin::kCurvingMap + builtin::kCurvingMap_size};
}

// The content hash (header bytes 32..39) over the payload, recomputed.
void rehash(std::vector<std::uint8_t>& b) {
  model::Fnv1a h;
  h.add(b.data() + kMapHeaderBytes, b.size() - kMapHeaderBytes);
  for (int i = 0; i < 8; ++i) b[32 + static_cast<unsigned>(i)] = static_cast<std::uint8_t>(h.h >> (8 * i));
}

// Bytes of one track quality class's definition (curving_map_format.hpp).
constexpr std::size_t kClassBytes = 1 + kQualityNameBytes + 1 + 8 + 4 + 4 + 8 + 8 * kQualityStatisticsSettings.size();

// Where the first class definition starts: after the axes, the grid's settings and the count.
std::size_t first_class_offset() {
  const CurvingMapGrid& g = test::builtin_curving_map().grid();
  return kMapHeaderBytes + 4 + 8 * g.curvature_per_m.size() + 4 + 8 * g.unbalanced_mps2.size() +
         8 * kCurvingMapGridSettings.size() + 4;
}

// Where the first steady cell starts: after the class definitions.
std::size_t first_cell_offset() {
  return first_class_offset() + kClassBytes * test::builtin_curving_map().quality_count();
}

// Where the first class's first cell starts: after every steady cell.
std::size_t first_quality_cell_offset() { return first_cell_offset() + 41 * test::builtin_curving_map().cell_count(); }

FormatStatus parse(const std::vector<std::uint8_t>& b) {
  CurvingMap map;
  MapHeader header;
  return parse_curving_map(b.data(), b.size(), map, header);
}

TEST(CurvingMapFormat, TheBuiltInMapAndItsRehashedCopyAreTaken) {
  std::vector<std::uint8_t> b = builtin_bytes();
  EXPECT_EQ(parse(b), FormatStatus::ok);
  rehash(b);
  EXPECT_EQ(parse(b), FormatStatus::ok);  // the control: rehashing alone changes nothing
}

TEST(CurvingMapFormat, TheBuiltInMapHoldsBothGermanClassesWithEstimatedMaximaAtLeastTheSteadyOnes) {
  const CurvingMap& m = test::builtin_curving_map();
  ASSERT_EQ(m.quality_count(), 2u);
  EXPECT_TRUE(m.holds(kQualityGermanLow));
  EXPECT_TRUE(m.holds(kQualityGermanHigh));
  EXPECT_TRUE(quality_name_equals(m.quality_class(0).name, "german-low"));
  EXPECT_EQ(m.find_quality("german-high"), kQualityGermanHigh);
  EXPECT_EQ(m.find_quality("ideal"), kQualityIdeal);
  EXPECT_EQ(m.find_quality("german"), -1);
  // Irregular track excites the vehicle: on the gentle curves at moderate speed (no failed cell),
  // each class's estimated maxima lie above the steady values, and the poorer class above the better.
  for (std::size_t j = 0; j < 6; ++j) {
    const QualityCell& low = m.quality_cell(0, 5, j);  // R 1500 m
    const QualityCell& high = m.quality_cell(1, 5, j);
    ASSERT_FALSE(low.failed() || high.failed()) << j;
    EXPECT_GT(low.dq_max, m.cell(5, j).dq_max) << j;
    EXPECT_GT(high.dq_max, low.dq_max) << j;
    EXPECT_GT(high.unloading_max, low.unloading_max) << j;
  }
}

TEST(CurvingMapFormat, ANonFiniteQualityCellValueIsRefused) {
  for (std::size_t field = 0; field < 2; ++field) {  // dq, unloading
    std::vector<std::uint8_t> b = builtin_bytes();
    const double bad = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(&b[first_quality_cell_offset() + 17 * 5 + 8 * field], &bad, 8);
    rehash(b);
    EXPECT_EQ(parse(b), FormatStatus::bad_cell) << field;
  }
}

TEST(CurvingMapFormat, AQualityClassWithABadCodeNameSourceOrStatisticIsRefused) {
  struct Patch {
    std::size_t at;
    std::uint8_t value;
  };
  const std::size_t c1 = first_class_offset() + kClassBytes;  // the second class (german-high)
  const Patch patches[] = {
      {c1, kQualityGermanLow},                                     // the first class's code again: a duplicate
      {c1, kQualityIdeal},                                         // ideal is the steady cells, never a class
      {c1, 7},                                                     // not a class code
      {c1 + 1, ' '},                                               // a name with a space
      {c1 + 1, 0},                                                 // no name
      {c1 + 1 + kQualityNameBytes - 1, 'x'},                       // no terminating NUL
      {c1 + 1 + kQualityNameBytes, 2},                             // an undefined source
      {c1 + 1 + kQualityNameBytes + 1 + 8 + 4 + 4 + 8 + 7, 0xFF},  // section length NaN
  };
  for (const Patch& p : patches) {
    std::vector<std::uint8_t> b = builtin_bytes();
    b[p.at] = p.value;
    rehash(b);
    EXPECT_EQ(parse(b), FormatStatus::bad_quality_class) << "byte " << p.at << " = " << int{p.value};
  }
}

TEST(CurvingMapFormat, AReservedHeaderWordThatIsNotZeroIsRefused) {
  std::vector<std::uint8_t> b = builtin_bytes();
  b[12] = 0xFF;
  EXPECT_EQ(parse(b), FormatStatus::bad_header);
}

TEST(CurvingMapFormat, ANonFiniteCellValueIsRefused) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (std::size_t field = 0; field < 5; ++field) {  // dq, unloading, speed, cant, run time
      std::vector<std::uint8_t> b = builtin_bytes();
      std::memcpy(&b[first_cell_offset() + 41 * 7 + 8 * field], &bad, 8);
      rehash(b);
      EXPECT_EQ(parse(b), FormatStatus::bad_cell) << field;
    }
  }
}

TEST(CurvingMapFormat, FlagBitsTheFormatDoesNotDefineAreRefused) {
  for (const std::uint8_t flags : {std::uint8_t{0x10}, std::uint8_t{0x80}, std::uint8_t{0xFF}}) {
    std::vector<std::uint8_t> b = builtin_bytes();
    b[first_cell_offset() + 41 * 3 + 40] = flags;
    rehash(b);
    EXPECT_EQ(parse(b), FormatStatus::bad_cell) << int{flags};
  }
  std::vector<std::uint8_t> b = builtin_bytes();
  b[first_cell_offset() + 41 * 3 + 40] = 0x0F;  // every defined flag: taken
  rehash(b);
  EXPECT_EQ(parse(b), FormatStatus::ok);
}

}  // namespace
}  // namespace derail::monitor

namespace derail::monitor {
namespace {

TEST(CurvingMapFormat, AMaximumSpeedBeyondTheModelsEnvelopeOrAResolutionBelow1MmPerSIsRefused) {
  // A fuzz finding: max_speed_mps 1.7e308 was taken, and safe_speed_mps() then answered inf.
  const CurvingMapGrid& g = test::builtin_curving_map().grid();
  const std::size_t settings = kMapHeaderBytes + 4 + 8 * g.curvature_per_m.size() + 4 + 8 * g.unbalanced_mps2.size();
  std::size_t index = 0;
  while (kCurvingMapGridSettings[index] != &CurvingMapGrid::max_speed_mps) ++index;
  for (const double bad : {1.7e308, model::kmh_to_mps(651.0)}) {
    std::vector<std::uint8_t> b = builtin_bytes();
    std::memcpy(&b[settings + 8 * index], &bad, 8);
    rehash(b);
    EXPECT_EQ(parse(b), FormatStatus::bad_grid) << bad;
  }
  // A fuzz finding too: a denormal speed resolution (the count of steps to the maximum overflowed).
  std::size_t res = 0;
  while (kCurvingMapGridSettings[res] != &CurvingMapGrid::speed_resolution_mps) ++res;
  for (const double bad : {4.9e-324, 1e-4}) {
    std::vector<std::uint8_t> b = builtin_bytes();
    std::memcpy(&b[settings + 8 * res], &bad, 8);
    rehash(b);
    EXPECT_EQ(parse(b), FormatStatus::bad_grid) << bad;
  }
  std::vector<std::uint8_t> b = builtin_bytes();
  const double slower = model::kmh_to_mps(400.0);  // the control: a lower maximum is taken
  std::memcpy(&b[settings + 8 * index], &slower, 8);
  rehash(b);
  EXPECT_EQ(parse(b), FormatStatus::ok);
}

}  // namespace
}  // namespace derail::monitor

namespace derail::monitor {
namespace {

// An axis given more nodes than it holds keeps its capacity and says so; a grid with one is not
// valid and a map refuses it (empty: every lookup unsafe).
TEST(CurvingMapGrid, MoreNodesThanTheAxisHoldsMakeTheGridInvalid) {
  CurvingMapGrid g = CurvingMapGrid::standard();
  ASSERT_STREQ(g.invalid_reason(), "");
  while (g.curvature_per_m.size() < CurvingMapGrid::kMaxCurvatures)
    EXPECT_TRUE(g.curvature_per_m.push_back(g.curvature_per_m[g.curvature_per_m.size() - 1] * 1.5));
  EXPECT_FALSE(g.curvature_per_m.overflowed());
  EXPECT_FALSE(g.curvature_per_m.push_back(1.0));
  EXPECT_TRUE(g.curvature_per_m.overflowed());
  EXPECT_EQ(g.curvature_per_m.size(), CurvingMapGrid::kMaxCurvatures);
  EXPECT_STREQ(g.invalid_reason(), "more nodes than the map can hold");
  auto map = std::make_unique<CurvingMap>();
  EXPECT_FALSE(map->set_grid(g));
  // The refused grid leaves an empty map: every prediction beyond it, no safe speed, even on straight.
  for (double k : {0.0, 1.0 / 2000.0}) {
    EXPECT_TRUE(map->predict(20.0, k, 0.0).beyond_map) << k;
    EXPECT_EQ(map->safe_speed_mps(k, 0.0, 0.8, 0.6), 0.0) << k;
  }
}

TEST(CurvingMapGrid, ANonPositiveSpeedResolutionOrMaximumIsInvalid) {
  for (double CurvingMapGrid::*field : {&CurvingMapGrid::speed_resolution_mps, &CurvingMapGrid::max_speed_mps}) {
    CurvingMapGrid g = CurvingMapGrid::standard();
    g.*field = 0.0;
    EXPECT_STREQ(g.invalid_reason(), "speed resolution and maximum must be > 0");
  }
}

}  // namespace
}  // namespace derail::monitor
