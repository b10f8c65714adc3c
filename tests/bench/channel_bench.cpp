// The cost of comparing two channels: a tick's record (the input digest, the decision and state
// hashes) and its comparison alone, and a master channel's tick against the same monitor's tick
// without a pair, on the same inputs in one run (compare the two as a ratio).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>

#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/channel_pair.hpp"

using namespace derail;

namespace {

std::unique_ptr<monitor::Monitor> make_monitor() {
  monitor::MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  return std::make_unique<monitor::Monitor>(s, nullptr);
}

// 300 km/h, R 3000 m from tick 400: speed at 100 Hz, geometry at 20 Hz.
template <class Sink>
void feed(Sink&& sink, long k) {
  if (k % 2 == 0) {
    monitor::InputSample s;
    s.motion = monitor::MotionInput{300.0 / 3.6, 0.0, true};
    sink(s);
  }
  if (k % 10 == 0) {
    monitor::InputSample s;
    s.geometry = monitor::GeometryInput{k > 400 ? 1.0 / 3000.0 : 0.0, 0.1, true};
    sink(s);
  }
}

void BM_MonitorTickAlone(benchmark::State& state) {
  auto m = make_monitor();
  long k = 0;
  for (auto _ : state) {
    const std::int64_t now = monitor::pair_tick_time_ns(static_cast<std::uint32_t>(k));
    feed([&](const monitor::InputSample& s) { m->receive(s, now); }, k);
    benchmark::DoNotOptimize(m->tick(now));
    ++k;
  }
}
BENCHMARK(BM_MonitorTickAlone)->MinTime(1.0);

void BM_MasterChannelTick(benchmark::State& state) {
  auto m = make_monitor();
  monitor::MasterChannel a(*m);
  long k = 0;
  for (auto _ : state) {
    feed([&](const monitor::InputSample& s) { a.receive(s); }, k);
    benchmark::DoNotOptimize(a.tick());
    ++k;
  }
}
BENCHMARK(BM_MasterChannelTick)->MinTime(1.0);

// The record of one tick and its comparison: what the pair adds to a tick.
void BM_RecordAndCompare(benchmark::State& state) {
  auto m = make_monitor();
  for (long k = 0; k < 600; ++k) {
    const std::int64_t now = monitor::pair_tick_time_ns(static_cast<std::uint32_t>(k));
    feed([&](const monitor::InputSample& s) { m->receive(s, now); }, k);
    m->tick(now);
  }
  monitor::InputDigest digest;
  monitor::CrossCheck check;
  monitor::InputSample speed;
  speed.motion = monitor::MotionInput{300.0 / 3.6, 0.0, true};
  std::uint32_t tick = 0;
  for (auto _ : state) {
    digest.begin_tick();
    digest.add(speed);
    const monitor::ChannelCheck c = monitor::make_check(tick++, digest, m->report(), m->vehicle());
    check.compare(c, c, 200.0);
    benchmark::DoNotOptimize(check.verdict());
  }
}
BENCHMARK(BM_RecordAndCompare);

}  // namespace
