// CAN codec cost: encode + decode (with E2E: CRC and alive counter) of every message of the frame
// set, and the codec work of one worst-case monitor tick: decode the three input frames, encode the
// four per-tick outputs, an alert and a health frame (in a real tick the inputs, the alert and the
// health frame come less often). Counters: tick_s, realtime_factor (5 ms of frames per CPU second).
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>

#include "derail/can/message_codec.hpp"

using namespace derail::can;

namespace {

VehicleMotion sample(VehicleMotion) { return {300.0, 0.12, true, 0}; }
TrackGeometry sample(TrackGeometry) { return {1.0 / 1500.0, 150.0, true, 0}; }
TrackPreview sample(TrackPreview) { return {1000.0, 1.0 / 1500.0, 150.0, 0}; }
DerailmentStatus sample(DerailmentStatus) {
  return {derail::monitor::AlertLevel::caution, 0.42, 1, derail::monitor::status_flag::flange_contact, 0.8, 0};
}
DerailmentWheelsA sample(DerailmentWheelsA) { return {{0.42, -0.11, 0.05, 0.2}, 0}; }
DerailmentWheelsB sample(DerailmentWheelsB) { return {{0.12, -0.03, 0.01, 0.07}, 0}; }
AxleForces sample(AxleForces) { return {{21.5, -4.0, 8.25, 1.5}, 0}; }
DerailmentAlert sample(DerailmentAlert) {
  return {
      derail::monitor::AlertLevel::warning,    0.85, 0, derail::monitor::AlertReason::dq_predicted_ahead, 3.2, 220.0,
      derail::monitor::SafeSpeedSource::ahead, 0};
}
MonitorHealth sample(MonitorHealth) { return {2, 140, 3, 0}; }

// One message's sender and receiver: encode with the next counter, decode, check it was accepted.
template <class Msg>
struct Link {
  Msg message = sample(Msg{});
  E2eCounter counter;
  E2eReceiver receiver;
  Msg received{};
  long rejects = 0;

  CanFrame send() {
    message.counter = counter.next();
    return encode(message).frame;
  }
  void receive(const CanFrame& frame) {
    if (!decode(frame, receiver, received).accepted()) ++rejects;
  }
};

}  // namespace

template <class Msg>
static void BM_EncodeDecode(benchmark::State& state) {
  Link<Msg> link;
  for (auto _ : state) {
    link.receive(link.send());
    benchmark::DoNotOptimize(link.received);
  }
  if (link.rejects != 0) state.SkipWithError("a frame was rejected: the codec benchmark measures a wrong path");
}
BENCHMARK_TEMPLATE(BM_EncodeDecode, VehicleMotion);
BENCHMARK_TEMPLATE(BM_EncodeDecode, TrackGeometry);
BENCHMARK_TEMPLATE(BM_EncodeDecode, TrackPreview);
BENCHMARK_TEMPLATE(BM_EncodeDecode, DerailmentStatus);
BENCHMARK_TEMPLATE(BM_EncodeDecode, DerailmentWheelsA);
BENCHMARK_TEMPLATE(BM_EncodeDecode, DerailmentWheelsB);
BENCHMARK_TEMPLATE(BM_EncodeDecode, AxleForces);
BENCHMARK_TEMPLATE(BM_EncodeDecode, DerailmentAlert);
BENCHMARK_TEMPLATE(BM_EncodeDecode, MonitorHealth);

// The monitor's side of one tick: 3 decodes and 6 encodes. The input frames come from the bus: they
// are encoded before the timed loop, one per alive-counter value, and received in sequence.
static void BM_TickFrames(benchmark::State& state) {
  Link<VehicleMotion> motion;
  Link<TrackGeometry> geometry;
  Link<TrackPreview> preview;
  E2eCounter status_counter, wheels_a_counter, wheels_b_counter, axle_counter, alert_counter, health_counter;
  DerailmentStatus status = sample(DerailmentStatus{});
  DerailmentWheelsA wheels_a = sample(DerailmentWheelsA{});
  DerailmentWheelsB wheels_b = sample(DerailmentWheelsB{});
  AxleForces axle = sample(AxleForces{});
  DerailmentAlert alert = sample(DerailmentAlert{});
  MonitorHealth health = sample(MonitorHealth{});
  std::array<CanFrame, kCounterModulo> in_motion{}, in_geometry{}, in_preview{};
  for (std::size_t c = 0; c < kCounterModulo; ++c) {
    in_motion[c] = motion.send();
    in_geometry[c] = geometry.send();
    in_preview[c] = preview.send();
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t c = k++ % kCounterModulo;
    motion.receive(in_motion[c]);
    geometry.receive(in_geometry[c]);
    preview.receive(in_preview[c]);
    status.counter = status_counter.next();
    wheels_a.counter = wheels_a_counter.next();
    wheels_b.counter = wheels_b_counter.next();
    axle.counter = axle_counter.next();
    alert.counter = alert_counter.next();
    health.counter = health_counter.next();
    benchmark::DoNotOptimize(encode(status));
    benchmark::DoNotOptimize(encode(wheels_a));
    benchmark::DoNotOptimize(encode(wheels_b));
    benchmark::DoNotOptimize(encode(axle));
    benchmark::DoNotOptimize(encode(alert));
    benchmark::DoNotOptimize(encode(health));
  }
  if (motion.rejects + geometry.rejects + preview.rejects != 0) state.SkipWithError("an input frame was rejected");
  const double n = static_cast<double>(state.iterations());
  state.counters["tick_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["realtime_factor"] = benchmark::Counter(0.005 * n, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TickFrames);
