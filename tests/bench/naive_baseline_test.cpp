// The naive baseline (tests/bench/naive/) computes what the real model computes with the conical
// contact, so the benchmark's speed-up is a ratio between two implementations of one model, not
// between two models (its suspension is its own, the contact the model's wheelset_contact).
//  1. One derivative, at a state that exercises every force (flange, bump stop, a lifted wheel,
//     moving rails, curve and cant): the two agree to round-off (1e-9 in every state rate; a
//     missing or wrong force of 1 N on any body would show as 3e-5 m/s^2 or more).
//  2. Whole runs: Y/Q and Q of every wheel at every tick, the fixed-step RK4 model against the
//     adaptive dopri5 baseline, within tolerances set by the integrators' difference (below).
//  3. The baseline with odeint's RK4 in the same sub-steps (the real model's speed band) follows
//     the real model to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "naive/naive_vehicle_model.hpp"

using namespace derail::model;
using derail::bench::NaiveIntegrator;
using derail::bench::NaiveVehicleModel;
using derail::bench::NaiveWheelOutput;

namespace {

int body_of_coordinate(int i) {
  for (int b = kBodies - 1; b > 0; --b)
    if (i >= body_offset(b)) return b;
  return 0;
}

std::vector<double> to_vector(const StateVector& q) { return std::vector<double>(q.data(), q.data() + kStates); }

// The baseline implements the conical contact's vehicle.
VehicleParams conical_vehicle() {
  VehicleParams p = default_high_speed_vehicle();
  p.contact_model = ContactModel::conical;
  return p;
}

TrackInput curve(double speed_kmh, double radius_m, double cant_m) {
  const double kappa = 1.0 / radius_m;
  return TrackInput::uniform(kmh_to_mps(speed_kmh), kappa, cant_angle_rad(cant_m, kappa));
}

struct RunDifference {
  double dq_max_abs = 0.0;      // largest |Y/Q naive - Y/Q fixed| over wheels and ticks (both on the rail)
  double q_max_rel = 0.0;       // largest |Q naive - Q fixed| / Q_static
  double dq_settled_abs = 0.0;  // the same as dq_max_abs over the last half of the run
  double q_settled_rel = 0.0;
  double dq_peak_fixed = 0.0;  // largest |Y/Q| of the fixed model (the run is not trivial)
  int lift_mismatches = 0;     // ticks x wheels where one says lifted and the other not
};

RunDifference compare_runs(const VehicleParams& p, const VehicleState& start, const TrackInput& in, double seconds,
                           NaiveIntegrator integrator = NaiveIntegrator::adaptive_dopri5) {
  Vehicle fixed(p);
  fixed.set_state(start);
  NaiveVehicleModel naive(p, integrator);
  naive.set_state(to_vector(start.q));
  const double q_static = fixed.dynamics().static_wheel_load_N();
  RunDifference r;
  const long ticks = std::lround(seconds / Vehicle::kTick_s);
  for (long k = 0; k < ticks; ++k) {
    const TickOutput& a = fixed.step(in);
    const std::vector<NaiveWheelOutput>& b = naive.step(in);
    for (int w = 0; w < kWheels; ++w) {
      const WheelOutput& wa = a.wheel[static_cast<std::size_t>(w)];
      const NaiveWheelOutput& wb = b[static_cast<std::size_t>(w)];
      const bool settled = 2 * k >= ticks;
      const double dq_rel = std::fabs(wb.Q_N - wa.Q_N) / q_static;
      r.q_max_rel = std::max(r.q_max_rel, dq_rel);
      if (settled) r.q_settled_rel = std::max(r.q_settled_rel, dq_rel);
      if (wa.lifted != wb.lifted) {
        ++r.lift_mismatches;
        continue;
      }
      if (wa.lifted) continue;
      r.dq_max_abs = std::max(r.dq_max_abs, std::fabs(wb.dq - wa.dq));
      if (settled) r.dq_settled_abs = std::max(r.dq_settled_abs, std::fabs(wb.dq - wa.dq));
      r.dq_peak_fixed = std::max(r.dq_peak_fixed, std::fabs(wa.dq));
    }
  }
  return r;
}

void print(const char* name, const RunDifference& r) {
  std::printf(
      "%s: max |dYQ| %.3g (settled %.3g), max |dQ|/Q0 %.3g (settled %.3g), peak |Y/Q| %.3f, lift mismatches %d\n", name,
      r.dq_max_abs, r.dq_settled_abs, r.q_max_rel, r.q_settled_rel, r.dq_peak_fixed, r.lift_mismatches);
}

}  // namespace

TEST(NaiveBaseline, DerivativeAgreesWithTheFixedModelToRoundOff) {
  for (CreepLaw law : {CreepLaw::linear, CreepLaw::heuristic}) {
    VehicleParams p = conical_vehicle();
    p.creep_law = law;
    const VehicleDynamics dyn(p);
    const NaiveVehicleModel naive(p);

    TrackInput in = curve(250.0, 1200.0, 0.10);
    in.at[0].curvature_per_m = 1.0 / 1000.0;  // the front of the vehicle in a tighter curve
    in.at[0].curvature_rate_per_m_s = 2e-5;   // and still entering it (a transition)
    in.at[1].cant_rate_radps = 0.004;
    in.at[1].rail_lateral_m = {1e-3, 2e-3};
    in.at[1].rail_lateral_rate_mps = {0.02, -0.01};
    in.at[2].rail_vertical_m = {-1e-3, 0.5e-3};
    in.at[2].rail_vertical_rate_mps = {0.05, 0.03};
    VehicleState s;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> small(-1e-3, 1e-3);
    for (int i = 0; i < kStates; ++i) s.q[i] = small(rng);
    s.pos(Body::carbody, Dof::y) = 0.035;       // bogie 1's bump stop (25 mm free gap)
    s.pos(Body::wheelset1, Dof::y) = 0.0105;    // left flange (9.1 mm clearance)
    s.pos(Body::wheelset3, Dof::roll) = 0.003;  // left wheel of wheelset 3 lifted
    const double tau_s = 0.002;

    const TrackFrame frame = TrackFrame::from(in);
    StateVector xdot;
    TickOutput contact;
    dyn.derivative(frame, tau_s, s.q, xdot, &contact);
    std::vector<NaiveWheelOutput> wheels(kWheels);
    const std::vector<double> naive_xdot = naive.derivative(in, tau_s, to_vector(s.q), &wheels);

    ASSERT_EQ(naive_xdot.size(), static_cast<std::size_t>(kStates));
    for (int i = 0; i < kStates; ++i) {
      EXPECT_NEAR(naive_xdot[static_cast<std::size_t>(i)], xdot[i], 1e-9)
          << "state rate " << i << " (" << body_name(body_of_coordinate(i % kDof)) << "), creep law "
          << static_cast<int>(law);
    }
    int lifted = 0, flange = 0;
    for (int w = 0; w < kWheels; ++w) {
      const WheelOutput& a = contact.wheel[static_cast<std::size_t>(w)];
      EXPECT_NEAR(wheels[static_cast<std::size_t>(w)].Y_N, a.Y_N, 1e-6) << "Y of wheel " << wheel_name(w);
      EXPECT_NEAR(wheels[static_cast<std::size_t>(w)].Q_N, a.Q_N, 1e-6) << "Q of wheel " << wheel_name(w);
      EXPECT_EQ(wheels[static_cast<std::size_t>(w)].lifted, a.lifted) << "lift of wheel " << wheel_name(w);
      lifted += a.lifted ? 1 : 0;
      flange += a.flange_contact ? 1 : 0;
    }
    // The state really exercises the non-linear elements.
    EXPECT_GE(lifted, 1);
    EXPECT_GE(flange, 1);
  }
}

// Tolerances. Without flange contact both integrators are far below 1e-6 in Y/Q (measured: 8e-7
// in the first tick's transient, 1e-10 once settled), so 1e-4 / 0.01 % of Q0 over the whole run and
// 1e-6 / 1e-6 Q0 over the settled half. The step into R 1500 m at 250 km/h hits the flange (stiff
// 14.7 MN/m): there the fixed model's own RK4 error dominates, at 250 km/h with the 4 sub-steps
// of its speed band (1.25 ms): 3.1e-3 in Y/Q and 0.17 % of Q0 against dopri5 (0.7e-3 with 8
// sub-steps), so 5e-3 and 0.25 % of Q0 over the run, 2e-4 and 0.05 % settled. (At 300 km/h the step
// now lifts inner wheels, the weights' lateral shifts loading the outer ones more, and two
// integrators part at the lift impacts: a comparison of implementations needs a case that stays
// on the rails.)
// At 10 km/h in R 500 m (stiff viscous creep) likewise RK4's error dominates (3.2e-4 in Y/Q in the
// first ticks against dopri5 at 1e-6 and at 1e-10; 4e-5 settled): 1e-3 and 0.1 %, 1e-4 settled.
// Would they catch a wrong force? Each 1 % change tried in the baseline alone (primary or secondary
// lateral stiffness, flange stiffness, anti-roll bar, wheelset spin inertia) fails at least one
// of these runs (measured with a scratch driver: in each case the most sensitive run differs by 14 to
// 1400 times its tolerance), and the derivative test above catches any error of 1 N in any force.
TEST(NaiveBaseline, StepIntoCurveR6000Cant150At300KmhAgrees) {
  const RunDifference r = compare_runs(conical_vehicle(), VehicleState{}, curve(300.0, 6000.0, 0.15), 4.0);
  print("R6000/150mm/300kmh", r);
  EXPECT_EQ(r.lift_mismatches, 0);
  EXPECT_GT(r.dq_peak_fixed, 0.05) << "the case should load the wheels laterally";
  EXPECT_LT(r.dq_max_abs, 1e-4);
  EXPECT_LT(r.q_max_rel, 1e-4);
  EXPECT_LT(r.dq_settled_abs, 1e-6);
  EXPECT_LT(r.q_settled_rel, 1e-6);
}

TEST(NaiveBaseline, StepIntoCurveR1500Cant150At250KmhWithFlangeContactAgrees) {
  const RunDifference r = compare_runs(conical_vehicle(), VehicleState{}, curve(250.0, 1500.0, 0.15), 4.0);
  print("R1500/150mm/250kmh", r);
  EXPECT_EQ(r.lift_mismatches, 0);
  EXPECT_GT(r.dq_peak_fixed, 0.5) << "the case should reach the flange";
  EXPECT_LT(r.dq_max_abs, 5e-3);
  EXPECT_LT(r.q_max_rel, 2.5e-3);
  EXPECT_LT(r.dq_settled_abs, 2e-4);
  EXPECT_LT(r.q_settled_rel, 5e-4);
}

TEST(NaiveBaseline, StepIntoCurveR500Cant150At10KmhAgrees) {
  const RunDifference r = compare_runs(conical_vehicle(), VehicleState{}, curve(10.0, 500.0, 0.15), 4.0);
  print("R500/150mm/10kmh", r);
  EXPECT_EQ(r.lift_mismatches, 0);
  EXPECT_GT(r.dq_peak_fixed, 0.05) << "the case should load the wheels laterally";
  EXPECT_LT(r.dq_max_abs, 1e-3);
  EXPECT_LT(r.q_max_rel, 1e-3);
  EXPECT_LT(r.dq_settled_abs, 1e-4);
  EXPECT_LT(r.q_settled_rel, 1e-4);
}

TEST(NaiveBaseline, StraightTrackFrom3MmOffsetAt300KmhAgrees) {
  VehicleState start;
  start.pos(Body::wheelset1, Dof::y) = 3e-3;
  const RunDifference r = compare_runs(conical_vehicle(), start, TrackInput::uniform(kmh_to_mps(300.0), 0.0, 0.0), 4.0);
  print("straight/3mm/300kmh", r);
  EXPECT_EQ(r.lift_mismatches, 0);
  EXPECT_GT(r.dq_peak_fixed, 0.05) << "the offset should load the wheels laterally";
  EXPECT_LT(r.dq_max_abs, 1e-4);
  EXPECT_LT(r.q_max_rel, 1e-4);
  EXPECT_LT(r.dq_settled_abs, 1e-6);
  EXPECT_LT(r.q_settled_rel, 1e-6);
}

// Same scheme, same steps: only the order of the floating-point operations differs (odeint sums the
// RK4 stages in another order, LU instead of a division), so 1e-9 even through the flange impact.
TEST(NaiveBaseline, Rk4VariantFollowsTheFixedModelToRoundOff) {
  const RunDifference r = compare_runs(conical_vehicle(), VehicleState{}, curve(250.0, 1500.0, 0.15), 2.0,
                                       NaiveIntegrator::rk4_model_substeps);
  print("rk4 R1500/150mm/250kmh", r);
  EXPECT_EQ(r.lift_mismatches, 0);
  EXPECT_GT(r.dq_peak_fixed, 0.5) << "the case should reach the flange";
  EXPECT_LT(r.dq_max_abs, 1e-9);
  EXPECT_LT(r.q_max_rel, 1e-9);
}
