// Prediction ahead cost per tick: PredictionAhead::update() (cached safe speed, and with a new
// preview every tick), CurvingMap::predict() and safe_speed_mps() on the standard grid (the
// built-in vehicle's map).
#include <benchmark/benchmark.h>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/track_input.hpp"
#include "derail/monitor/prediction_ahead.hpp"
#include "support/builtin_map.hpp"

using namespace derail;

namespace {
const monitor::CurvingMap& standard_map() { return test::builtin_curving_map(); }
monitor::Preview preview(double radius_m, double cant_m) {
  monitor::Preview p;
  p.valid = true;
  p.distance_m = 2000.0;
  p.curvature_per_m = 1.0 / radius_m;
  p.cant_rad = model::cant_angle_rad(cant_m, p.curvature_per_m);
  return p;
}
}  // namespace

static void BM_UpdateSamePreview(benchmark::State& state) {
  monitor::PredictionAhead pa(standard_map());
  const monitor::Preview p = preview(800.0, 0.12);
  double d = 0.0;
  for (auto _ : state) {
    d += 0.3;
    if (d > 1900.0) d = 0.0;
    benchmark::DoNotOptimize(pa.update(60.0 + 1e-4 * d, p, d, monitor::QualityPick::ideal()));
  }
}
BENCHMARK(BM_UpdateSamePreview);

static void BM_UpdateNewPreviewEveryTick(benchmark::State& state) {
  monitor::PredictionAhead pa(standard_map());
  int i = 0;
  for (auto _ : state) {
    const monitor::Preview p = preview(300.0 + 7.0 * (i % 1000), 0.001 * (i % 150));
    ++i;
    benchmark::DoNotOptimize(pa.update(50.0, p, 0.0, monitor::QualityPick::ideal()));
  }
}
BENCHMARK(BM_UpdateNewPreviewEveryTick);

static void BM_Predict(benchmark::State& state) {
  const monitor::CurvingMap& m = standard_map();
  double v = 20.0;
  for (auto _ : state) {
    v = v > 80.0 ? 20.0 : v + 0.01;
    benchmark::DoNotOptimize(m.predict(v, 1.0 / 800.0, 0.08));
  }
}
BENCHMARK(BM_Predict);

static void BM_SafeSpeed(benchmark::State& state) {
  const monitor::CurvingMap& m = standard_map();
  int i = 0;
  for (auto _ : state) {
    const double r = 300.0 + 7.0 * (i++ % 1000);
    benchmark::DoNotOptimize(m.safe_speed_mps(1.0 / r, 0.08, 0.65, 0.6));
  }
}
BENCHMARK(BM_SafeSpeed);

// Safe speeds on the standard map for a few curves (printed once, as counters).
static void BM_SafeSpeedTable(benchmark::State& state) {
  const monitor::CurvingMap& m = standard_map();
  const double radius = static_cast<double>(state.range(0)), cant_m = static_cast<double>(state.range(1)) * 1e-3;
  const double k = 1.0 / radius, cant = model::cant_angle_rad(cant_m, k);
  double vs = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(vs = m.safe_speed_mps(k, cant, 0.65, 0.6));
  state.counters["safe_kmh"] = model::mps_to_kmh(vs);
  state.counters["fra_safe_kmh"] = model::mps_to_kmh(m.safe_speed_mps(k, cant, 0.8, 0.9));
}
BENCHMARK(BM_SafeSpeedTable)
    ->Args({4000, 100})
    ->Args({2000, 150})
    ->Args({1000, 120})
    ->Args({600, 0})
    ->Args({600, 150})
    ->Args({300, 100});
