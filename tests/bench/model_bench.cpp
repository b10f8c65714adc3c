// Model cost: one derivative evaluation, and one 5 ms tick (the speed band's RK4 sub-steps + samples + outputs), for
// each creep law and contact model side by side (contact 0: conical, 1: profile), so that one run
// compares the profile contact's tick with the conical one's.
// realtime_factor = simulated seconds per CPU second. The naive baseline side by side: baseline_bench.cpp.
#include <benchmark/benchmark.h>

#include "derail/model/body_index.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/profile_contact.hpp"
#include "derail/model/vehicle.hpp"

using namespace derail::model;

namespace {
TrackInput curve_input() {
  const double kappa = 1.0 / 3000.0;
  return TrackInput::uniform(kmh_to_mps(300.0), kappa, cant_angle_rad(0.1, kappa));
}

Vehicle settled_vehicle(CreepLaw law, ContactModel contact) {
  VehicleParams p = default_high_speed_vehicle();
  p.creep_law = law;
  p.contact_model = contact;
  Vehicle v(p);
  const TrackInput in = curve_input();
  for (int k = 0; k < 2000; ++k) v.step(in);
  return v;
}
}  // namespace

// One derivative as the tick calls it: with the frame's terms computed once a tick.
static void BM_Derivative(benchmark::State& state) {
  const Vehicle v = settled_vehicle(static_cast<CreepLaw>(state.range(0)), static_cast<ContactModel>(state.range(1)));
  const TrackFrame frame = TrackFrame::from(curve_input());
  const TickTerms terms = v.dynamics().tick_terms(frame);
  StateVector xdot;
  for (auto _ : state) {
    v.dynamics().derivative(terms, 0.0, v.state().q, xdot);
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_Derivative)
    ->ArgsProduct({{static_cast<int>(CreepLaw::linear), static_cast<int>(CreepLaw::heuristic)},
                   {static_cast<int>(ContactModel::conical), static_cast<int>(ContactModel::profile)}})
    ->ArgNames({"heuristic", "profile"});

// The four wheelsets' profile contact at the settled state, as the derivative calls it once: with
// BM_Derivative, the contact's share of a derivative.
static void BM_ProfileContactFourWheelsets(benchmark::State& state) {
  const Vehicle v = settled_vehicle(static_cast<CreepLaw>(state.range(0)), ContactModel::profile);
  const TrackInput in = curve_input();
  const TrackFrame frame = TrackFrame::from(in);
  const StateVector& q = v.state().q;
  std::array<WheelsetMotion, kWheelsets> motion;
  std::array<double, kWheelsets> kappa;
  for (int i = 0; i < kWheelsets; ++i) {
    const int b = wheelset_body(i), o = body_offset(b), ov = kDof + o;
    motion[static_cast<unsigned>(i)] = {q[o], q[o + 1], q[o + 2], q[o + 3], q[ov], q[ov + 1], q[ov + 2], q[ov + 3]};
    kappa[static_cast<unsigned>(i)] = frame.curvature_per_m[static_cast<unsigned>(b)];
  }
  std::array<WheelsetContact, kWheelsets> out;
  for (auto _ : state) {
    profile_wheelset_contacts(v.dynamics().profile_contact_params(), kWheelsets, motion.data(), frame.rail.data(),
                              in.speed_mps, kappa.data(), out.data());
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_ProfileContactFourWheelsets)
    ->Arg(static_cast<int>(CreepLaw::linear))
    ->Arg(static_cast<int>(CreepLaw::heuristic))
    ->ArgName("heuristic");

// One derivative from the frame alone (its terms computed inside, as every derivative did before
// they were computed once a tick): the difference to BM_Derivative is what that saves per call.
static void BM_DerivativeFromFrame(benchmark::State& state) {
  const Vehicle v = settled_vehicle(static_cast<CreepLaw>(state.range(0)), static_cast<ContactModel>(state.range(1)));
  const TrackFrame frame = TrackFrame::from(curve_input());
  StateVector xdot;
  for (auto _ : state) {
    v.dynamics().derivative(frame, 0.0, v.state().q, xdot);
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_DerivativeFromFrame)
    ->ArgsProduct({{static_cast<int>(CreepLaw::linear), static_cast<int>(CreepLaw::heuristic)},
                   {static_cast<int>(ContactModel::conical), static_cast<int>(ContactModel::profile)}})
    ->ArgNames({"heuristic", "profile"});

static void BM_Tick(benchmark::State& state) {
  Vehicle v = settled_vehicle(static_cast<CreepLaw>(state.range(0)), static_cast<ContactModel>(state.range(1)));
  const TrackInput in = curve_input();
  for (auto _ : state) {
    const TickOutput& out = v.step(in);
    benchmark::DoNotOptimize(out);
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(Vehicle::kTick_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // CPU time per 5 ms tick, as a counter (the Time column is wall-clock time).
  state.counters["tick_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["substeps"] = Vehicle::substeps_at(in.speed_mps);
}
BENCHMARK(BM_Tick)
    ->ArgsProduct({{static_cast<int>(CreepLaw::linear), static_cast<int>(CreepLaw::heuristic)},
                   {static_cast<int>(ContactModel::conical), static_cast<int>(ContactModel::profile)}})
    ->ArgNames({"heuristic", "profile"});

// One tick in each speed band (R 500 m, 100 mm cant, heuristic creep, profile contact): the bands'
// costs side by side, 4n + 1 derivatives each.
static void BM_TickInBand(benchmark::State& state) {
  Vehicle v(default_high_speed_vehicle());
  const double kappa = 1.0 / 500.0;
  const double speed_mps = kmh_to_mps(static_cast<double>(state.range(0)));
  const TrackInput in = TrackInput::uniform(speed_mps, kappa, cant_angle_rad(0.1, kappa));
  for (int k = 0; k < 2000; ++k) v.step(in);
  for (auto _ : state) {
    const TickOutput& out = v.step(in);
    benchmark::DoNotOptimize(out);
  }
  state.counters["substeps"] = Vehicle::substeps_at(in.speed_mps);
}
BENCHMARK(BM_TickInBand)->Arg(10)->Arg(30)->Arg(60)->ArgName("kmh");
