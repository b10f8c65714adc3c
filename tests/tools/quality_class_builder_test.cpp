// The builder's track quality classes: the statistic against closed forms, a class of flat
// "measured" track against the steady values it must reproduce (nothing lost for the ideal case),
// a generated class above the steady values and the poorer spectrum above the better, the look-up
// picks, and bit-for-bit determinism over thread counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/monitor/curving_map_format.hpp"
#include "derail/tools/curving_map_builder.hpp"

namespace derail::tools {
namespace {

using monitor::CurvingMap;
using monitor::CurvingMapGrid;
using monitor::QualityPick;

TEST(QualityStatistic, PercentileIsTheNearestRank) {
  std::vector<double> v;
  for (int i = 10000; i >= 1; --i) v.push_back(i);       // 1 ... 10000, unsorted
  EXPECT_EQ(percentile_nearest_rank(v, 99.85), 9985.0);  // rank ceil(0.9985 * 10000)
  EXPECT_EQ(percentile_nearest_rank(v, 100.0), 10000.0);
  EXPECT_EQ(percentile_nearest_rank({7.0}, 99.85), 7.0);
  EXPECT_EQ(percentile_nearest_rank({}, 99.85), 0.0);
}

TEST(QualityStatistic, EstimatedMaximumIsMeanPlusKSampleStandardDeviations) {
  // mean 3, sample variance 2.5
  EXPECT_NEAR(estimated_maximum({1, 2, 3, 4, 5}, 3.0), 3.0 + 3.0 * std::sqrt(2.5), 1e-12);
  EXPECT_EQ(estimated_maximum({0.4}, 3.0), 0.4);  // one section: no spread to estimate
  EXPECT_EQ(estimated_maximum({0.3, 0.3, 0.3}, 3.0), 0.3);
}

// A short generated class: one 900 m track, sections of 100 m (6 a run).
QualityClassInput short_class(track::Spectrum spectrum, std::uint64_t seed) {
  monitor::QualityStatistics st;
  st.section_m = 100.0;
  QualityClassInput q = spectrum_quality_class(spectrum, seed, 1, st);
  track::SpectrumOptions o;
  o.length_m = 900.0;
  track::IrregularityResult g = track::TrackIrregularity::from_spectrum(spectrum, seed, o);
  g.track.set_lead_in(st.lead_in_m);
  q.runs = {std::make_shared<const track::TrackIrregularity>(std::move(g.track))};
  q.definition.sections_per_run = 7;  // (900 - 150) / 100
  return q;
}

CurvingMapGrid small_grid() {
  CurvingMapGrid g;
  g.curvature_per_m = {0.0, 1.0 / 1500, 1.0 / 700};
  g.unbalanced_mps2 = {0.0, 1.0, 2.0};
  return g;
}

TEST(QualityClassBuilder, FlatMeasuredTrackGivesTheSteadyValuesWithNoSpread) {
  const std::vector<double> s{0.0, 1000.0, 3000.0};
  const std::vector<double> zero(3, 0.0);
  const track::IrregularityResult flat = track::TrackIrregularity::from_samples(s, zero, zero, zero, zero);
  ASSERT_TRUE(flat.ok());
  const MeasuredQualityClass q = measured_quality_class(monitor::kQualityMeasuredFirst, "flat", flat.track);
  ASSERT_TRUE(q.error.empty()) << q.error;
  EXPECT_EQ(q.input.definition.sections_per_run, 11u);  // (3000 - 150) / 250
  const model::VehicleParams p = model::default_high_speed_vehicle();
  const CurvingMapGrid g = monitor::CurvingMapGrid::standard();
  for (const double radius : {1500.0, 700.0}) {
    const monitor::CellOperatingPoint op = monitor::cell_operating_point(g, 1.0 / radius, 1.0);
    const monitor::CurvingCell steady = simulate_steady_curve(p, g, op.speed_mps, 1.0 / radius, op.cant_rad);
    const IrregularCurveRun r = simulate_irregular_curve(p, g, q.input, op.speed_mps, 1.0 / radius, op.cant_rad);
    ASSERT_FALSE(r.cell.failed());
    ASSERT_EQ(r.section_dq.size(), 11u);
    // Steady curving: every section the same, the 2 m mean the raw value; the steady cell also
    // holds the entry's peak, so it is the upper one.
    for (double x : r.section_dq) EXPECT_NEAR(x, r.section_dq.back(), 1e-3) << radius;
    EXPECT_LE(r.cell.dq_max, steady.dq_max + 1e-3) << radius;
    EXPECT_NEAR(r.cell.dq_max, steady.dq_max, 0.02) << radius;
    EXPECT_NEAR(r.cell.unloading_max, steady.unloading_max, 0.02) << radius;
  }
}

TEST(QualityClassBuilder, MeasuredClassesAreCheckedForCodeNameAndLength) {
  const std::vector<double> s{0.0, 3000.0};
  const std::vector<double> zero(2, 0.0);
  const track::IrregularityResult flat = track::TrackIrregularity::from_samples(s, zero, zero, zero, zero);
  EXPECT_FALSE(measured_quality_class(monitor::kQualityGermanLow, "x", flat.track).error.empty());
  EXPECT_FALSE(measured_quality_class(32, "x", flat.track).error.empty());
  EXPECT_FALSE(measured_quality_class(16, "german-low", flat.track).error.empty());
  EXPECT_FALSE(measured_quality_class(16, "has space", flat.track).error.empty());
  EXPECT_FALSE(measured_quality_class(16, "sixteen-chars-xx", flat.track).error.empty());
  const std::vector<double> short_s{0.0, 300.0};
  const track::IrregularityResult shorter = track::TrackIrregularity::from_samples(short_s, zero, zero, zero, zero);
  EXPECT_FALSE(measured_quality_class(16, "short", shorter.track).error.empty());
  EXPECT_TRUE(measured_quality_class(16, "line-7", flat.track).error.empty());
}

struct SmallMaps {
  CurvingMap one_thread, two_threads;
};
const SmallMaps& small_maps() {
  static const SmallMaps m = [] {
    const std::vector<QualityClassInput> classes{short_class(track::Spectrum::german_low, 5),
                                                 short_class(track::Spectrum::german_high, 5)};
    SmallMaps r;
    CurvingMapBuild a = build_curving_map(model::default_high_speed_vehicle(), small_grid(), classes, 1);
    CurvingMapBuild b = build_curving_map(model::default_high_speed_vehicle(), small_grid(), classes, 2);
    EXPECT_TRUE(a.ok() && b.ok());
    if (a.ok()) r.one_thread = *a.map;
    if (b.ok()) r.two_threads = *b.map;
    return r;
  }();
  return m;
}

TEST(QualityClassBuilder, IrregularTrackLiesAboveSteadyAndThePoorerClassAboveTheBetter) {
  const CurvingMap& m = small_maps().one_thread;
  ASSERT_EQ(m.quality_count(), 2u);
  for (std::size_t i = 1; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const auto& low = m.quality_cell(0, i, j);
      const auto& high = m.quality_cell(1, i, j);
      if (low.failed() || high.failed()) continue;
      EXPECT_GT(low.unloading_max, m.cell(i, j).unloading_max) << i << "," << j;
      EXPECT_GT(high.unloading_max, low.unloading_max) << i << "," << j;
    }
  }
}

TEST(QualityClassBuilder, PicksChooseTheirValuesAndTheEnvelopeIsTheWorst) {
  const CurvingMap& m = small_maps().one_thread;
  const double k = 1.0 / 1000, phi = 0.1, v = model::kmh_to_mps(150.0);
  const auto ideal = m.predict(v, k, phi);
  const auto low = m.predict(v, k, phi, m.pick(monitor::kQualityGermanLow));
  const auto high = m.predict(v, k, phi, m.pick(monitor::kQualityGermanHigh));
  const auto unknown = m.predict(v, k, phi, m.pick(20));  // not held: the envelope
  EXPECT_EQ(m.pick(monitor::kQualityIdeal), QualityPick::ideal());
  EXPECT_EQ(m.pick(20), QualityPick::envelope());
  EXPECT_LT(ideal.unloading_max, low.unloading_max);
  EXPECT_LT(low.unloading_max, high.unloading_max);
  EXPECT_EQ(unknown.unloading_max, std::max(low.unloading_max, high.unloading_max));
  EXPECT_EQ(unknown.dq_max, std::max(low.dq_max, high.dq_max));
  // The safe speeds order the same way.
  const double s_ideal = m.safe_speed_mps(k, phi, 0.65, 0.6);
  const double s_low = m.safe_speed_mps(k, phi, 0.65, 0.6, m.pick(monitor::kQualityGermanLow));
  const double s_high = m.safe_speed_mps(k, phi, 0.65, 0.6, m.pick(monitor::kQualityGermanHigh));
  EXPECT_GE(s_ideal, s_low);
  EXPECT_GE(s_low, s_high);
  EXPECT_EQ(m.safe_speed_mps(k, phi, 0.65, 0.6, m.pick(20)), std::min(s_low, s_high));
}

TEST(QualityClassBuilder, TheMapIsTheSameBitForBitOverThreadCountsAndRoundTripsThroughItsFile) {
  const SmallMaps& m = small_maps();
  std::vector<std::uint8_t> a(monitor::serialised_size(m.one_thread)), b(monitor::serialised_size(m.two_threads));
  ASSERT_EQ(monitor::serialise_curving_map(m.one_thread, 1, a.data(), a.size()), a.size());
  ASSERT_EQ(monitor::serialise_curving_map(m.two_threads, 1, b.data(), b.size()), b.size());
  EXPECT_EQ(a, b);
  CurvingMap back;
  monitor::MapHeader h;
  ASSERT_EQ(monitor::parse_curving_map(a.data(), a.size(), back, h), monitor::FormatStatus::ok);
  ASSERT_EQ(back.quality_count(), 2u);
  EXPECT_EQ(std::memcmp(&back.quality_cell(1, 2, 2).dq_max, &m.one_thread.quality_cell(1, 2, 2).dq_max, 8), 0);
}

}  // namespace
}  // namespace derail::tools
