// A whole monitor tick (decode, inputs, track follower, model, Y/Q processing, alerts, prediction
// ahead, encode), fed at the real input rates on a curve. Besides Google Benchmark's mean, the
// per-tick distribution over the run (p50/p99/max, ns) as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "derail/can/message_codec.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/curving_map.hpp"
#include "support/builtin_map.hpp"

using namespace derail;

static void BM_MonitorTick(benchmark::State& state) {
  const monitor::CurvingMap& map = test::builtin_curving_map();
  monitor::MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  monitor::CanMonitor m(s, &map);
  can::E2eCounter vm, tg, tp;
  monitor::TickFrames out;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  long k = 0;
  for (auto _ : state) {
    const std::int64_t now = 1'000'000'000LL + k * 5'000'000LL;
    const auto t0 = std::chrono::steady_clock::now();
    if (k % 2 == 0) m.receive(can::encode(can::VehicleMotion{300.0, 0.0, true, vm.next()}).frame, now);
    if (k % 10 == 0)
      m.receive(can::encode(can::TrackGeometry{k > 400 ? 1.0 / 3000.0 : 0.0, 100.0, true, tg.next()}).frame, now);
    if (k % 20 == 0) m.receive(can::encode(can::TrackPreview{1000.0, 1.0 / 3000.0, 100.0, tp.next()}).frame, now);
    benchmark::DoNotOptimize(m.tick(now, out));
    ns.push_back(static_cast<double>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count()));
    ++k;
  }
  std::sort(ns.begin(), ns.end());
  auto pct = [&](double p) {
    return ns.empty() ? 0.0 : ns[static_cast<std::size_t>(p * static_cast<double>(ns.size() - 1))];
  };
  state.counters["p50_ns"] = pct(0.5);
  state.counters["p99_ns"] = pct(0.99);
  state.counters["max_ns"] = ns.empty() ? 0.0 : ns.back();
  state.counters["realtime_factor"] =
      benchmark::Counter(0.005 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MonitorTick)->MinTime(2.0);

// The criteria of the standards alone (CriteriaEvaluator::update: both force samples of a tick, the
// three windows scanned at each), on the forces of a model running 300 km/h in R 3000 m, and at
// 10 km/h, where the 2 m and 5 ft windows hold the most samples.
static void BM_CriteriaTick(benchmark::State& state) {
  const double kmh = static_cast<double>(state.range(0));
  model::Vehicle v(model::default_high_speed_vehicle());
  const double kappa = 1.0 / 3000.0;
  const model::TrackInput in =
      model::TrackInput::uniform(model::kmh_to_mps(kmh), kappa, model::cant_angle_rad(0.1, kappa));
  for (int k = 0; k < 200; ++k) v.step(in);
  const model::TickOutput tick = v.step(in);
  monitor::CriteriaEvaluator e({}, v.dynamics().static_wheel_load_N());
  const double step = model::kmh_to_mps(kmh) * 0.005;
  for (int k = 0; k < 2000; ++k) e.update(tick, step, 0.005);  // fill the windows
  for (auto _ : state) benchmark::DoNotOptimize(e.update(tick, step, 0.005));
}
BENCHMARK(BM_CriteriaTick)->Arg(300)->Arg(10)->MinTime(1.0);
