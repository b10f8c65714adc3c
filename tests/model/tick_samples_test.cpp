// The force samples inside a tick (TickOutput::sample) and Vehicle::evaluate (the outputs at the
// start of a run). References: the sub-steps integrated here with the model's own RK4 and
// dynamics (independent of Vehicle::step's bookkeeping), and the first tick of a run.
#include <gtest/gtest.h>

#include <cmath>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/rk4.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/model/vehicle_dynamics.hpp"

using namespace derail::model;

namespace {

TrackInput curve_at(double speed_kmh) {
  const double kappa = 1.0 / 1500.0;
  return TrackInput::uniform(kmh_to_mps(speed_kmh), kappa, cant_angle_rad(0.15, kappa));
}

}  // namespace

TEST(TickSamples, LastSampleIsTheTickEndExactly) {
  Vehicle v(default_high_speed_vehicle());
  const TrackInput in = curve_at(300.0);
  for (int k = 0; k < 50; ++k) {
    const TickOutput& out = v.step(in);
    const ForceSample& last = out.sample.back();
    ASSERT_EQ(last.at_s, Vehicle::kTick_s);
    for (int i = 0; i < kWheels; ++i) {
      ASSERT_EQ(last.wheel[static_cast<unsigned>(i)].Y_N, out.wheel[static_cast<unsigned>(i)].Y_N) << "tick " << k;
      ASSERT_EQ(last.wheel[static_cast<unsigned>(i)].Q_N, out.wheel[static_cast<unsigned>(i)].Q_N) << "tick " << k;
    }
    for (int a = 0; a < kWheelsets; ++a)
      ASSERT_EQ(last.sum_y_N[static_cast<unsigned>(a)], out.sum_y_N[static_cast<unsigned>(a)]);
  }
}

// The mid-tick sample is the dynamics evaluated on the state after half the sub-steps: integrated
// here step by step from the same state, it agrees to the last bit (same operations, same order).
TEST(TickSamples, MidSampleIsTheStateAfterHalfTheSubstepsBitForBit) {
  const VehicleParams p = default_high_speed_vehicle();
  Vehicle v(p);
  const TrackInput in = curve_at(300.0);
  for (int k = 0; k < 100; ++k) v.step(in);  // into the curve's transient
  const StateVector start = v.state().q;
  const TickOutput& out = v.step(in);

  VehicleDynamics dynamics(p);
  const TrackFrame frame = TrackFrame::from(in);
  StateVector x = start;
  Rk4Workspace<kStates> work;
  auto f = [&](double tau, const StateVector& s, StateVector& xdot) { dynamics.derivative(frame, tau, s, xdot); };
  const int substeps = Vehicle::substeps_at(in.speed_mps);
  const double h = Vehicle::kTick_s / substeps;
  const int half = substeps / TickOutput::kSamplesPerTick;
  for (int k = 0; k < half; ++k) rk4_step<kStates>(f, k * h, h, x, work);
  TickOutput reference;
  StateVector xdot;
  dynamics.derivative(frame, half * h, x, xdot, &reference);

  const ForceSample& mid = out.sample.front();
  EXPECT_EQ(mid.at_s, half * h);
  EXPECT_EQ(mid.at_s, 0.5 * Vehicle::kTick_s);
  for (int i = 0; i < kWheels; ++i) {
    const auto u = static_cast<unsigned>(i);
    EXPECT_EQ(mid.wheel[u].Y_N, reference.wheel[u].Y_N) << wheel_name(i);
    EXPECT_EQ(mid.wheel[u].Q_N, reference.wheel[u].Q_N) << wheel_name(i);
    // With the profile contact the transient at 300 km/h lifts inner wheels now and then: a lifted
    // wheel's dq is 0 by definition (tick_output.hpp), Y/Q elsewhere.
    EXPECT_EQ(mid.wheel[u].lifted, reference.wheel[u].lifted) << wheel_name(i);
    EXPECT_EQ(mid.wheel[u].dq, reference.wheel[u].lifted ? 0.0 : reference.wheel[u].Y_N / reference.wheel[u].Q_N)
        << wheel_name(i);
  }
  // And it is not the tick's end: the transient moves within 2.5 ms.
  EXPECT_NE(mid.wheel[0].Y_N, out.wheel[0].Y_N);
}

// EN 14363 evaluates every 0.5 m at most: the samples are V x 2.5 ms apart, 0.451 m at 650 km/h.
TEST(TickSamples, SpacingAtTheEnvelopeSpeedIsAtMostHalfAMetre) {
  const double spacing_s = Vehicle::kTick_s / TickOutput::kSamplesPerTick;
  EXPECT_NEAR(Vehicle::kEnvelopeMaxSpeed_mps * spacing_s, 0.4514, 1e-4);
  EXPECT_LE(Vehicle::kEnvelopeMaxSpeed_mps * spacing_s, 0.5);
  EXPECT_GT(Vehicle::kEnvelopeMaxSpeed_mps * Vehicle::kTick_s, 0.5);  // one sample per tick would not do
}

// The outputs at time 0 of a run belong to the run's input: at 300 km/h on straight track the
// centred vehicle is in equilibrium, so time 0 must equal the first tick's outputs (1e-4: with the
// profile contact the centred vehicle at speed settles vertically by under 2 micrometres,
// static_equilibrium_test, which moves Y/Q by about 1e-5 in the first tick), while at standstill
// (the constructor's) the tread normal force alone gives a Y/Q of the tread's slope, about 0.05.
TEST(TickSamples, EvaluateGivesTheRunsOwnOutputsAtTimeZero) {
  const VehicleParams p = default_high_speed_vehicle();
  Vehicle at_rest(p);
  Vehicle v(p);
  const TrackInput in = TrackInput::uniform(kmh_to_mps(300.0), 0.0, 0.0);
  const TickOutput standstill_offset = at_rest.evaluate(TrackInput{});
  const TickOutput t0 = v.evaluate(in);
  const TickOutput t1 = v.step(in);
  double worst_vs_first = 0.0, worst_vs_rest = 0.0;
  for (int i = 0; i < kWheels; ++i) {
    const auto u = static_cast<unsigned>(i);
    worst_vs_first = std::fmax(worst_vs_first, std::fabs(t0.wheel[u].dq - t1.wheel[u].dq));
    worst_vs_rest = std::fmax(worst_vs_rest, std::fabs(t0.wheel[u].dq - standstill_offset.wheel[u].dq));
    for (const ForceSample& sample : t0.sample) EXPECT_EQ(sample.wheel[u].Y_N, t0.wheel[u].Y_N);
  }
  EXPECT_LT(worst_vs_first, 1e-4) << "time 0 should look like the first tick of the same run";
  EXPECT_GT(worst_vs_rest, 0.02) << "time 0 at speed should differ from standstill";
  EXPECT_EQ(t0.status & kStatusInvalidInput, 0);
}

TEST(TickSamples, EvaluateRefusesAnInvalidInputAndKeepsTheOutputs) {
  Vehicle v(default_high_speed_vehicle());
  const TickOutput before = v.output();
  TrackInput bad = TrackInput::uniform(-1.0, 0.0, 0.0);
  const TickOutput& after = v.evaluate(bad);
  EXPECT_NE(after.status & kStatusInvalidInput, 0);
  EXPECT_EQ(after.wheel[0].Y_N, before.wheel[0].Y_N);
  EXPECT_EQ(v.ticks(), 0);
}
