// The curving map as the builder makes it, against direct steady-curving runs of the model: its
// monotonicity, the safe speed (replayed in the model at that speed and 10 % above), unloading as
// the governing limit for a high-CG vehicle, and bit-for-bit determinism over thread counts.
#include "derail/tools/curving_map_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle.hpp"

namespace derail::monitor {
namespace {

CurvingMap build(const model::VehicleParams& params, const CurvingMapGrid& grid, int threads) {
  const tools::CurvingMapBuild b = tools::build_curving_map(params, grid, {}, threads);
  EXPECT_TRUE(b.ok()) << b.error;
  return b.ok() ? *b.map : CurvingMap{};
}

using model::kmh_to_mps;
using model::mps_to_kmh;

// The test grid: curves R = 1500, 800, 450, 250 m (straight first), a = -0.5 ... 3.0 m/s^2.
CurvingMapGrid test_grid() {
  CurvingMapGrid g;
  g.curvature_per_m = {0.0, 1.0 / 1500, 1.0 / 800, 1.0 / 450, 1.0 / 250};
  g.unbalanced_mps2 = {-0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  return g;
}

const CurvingMap& shared_map() {
  static const CurvingMap map = build(model::default_high_speed_vehicle(), test_grid(), 2);
  return map;
}

// An independent sweep-style run (tools/src/speed_sweep.cpp run_sweep_case): 5 s transition, 12 s
// to settle, maxima over the next 5 s. Left-hand curve, cant height in m.
struct Direct {
  double dq_max = 0.0, unloading_max = 0.0;
  double dq_max_before_unloading_limit = 0.0;  // over the ticks before unloading first reaches 0.9 (or a lift)
  bool lift = false, reset = false;
};
Direct sweep_run(const model::VehicleParams& params, double speed_mps, double radius_m, double cant_m) {
  model::Vehicle v(params);
  const double kappa = 1.0 / radius_m;
  const double cant = model::cant_angle_rad(cant_m, kappa);
  const long transition = 1000, settle = 2400, window = 1000;
  Direct d;
  bool unloading_limit = false;
  for (long k = 0; k < settle + window; ++k) {
    const double ramp = k < transition ? static_cast<double>(k) / static_cast<double>(transition) : 1.0;
    const model::TickOutput& out = v.step(model::TrackInput::uniform(speed_mps, ramp * kappa, ramp * cant));
    unloading_limit = unloading_limit || out.unloading_max >= 0.9 || (out.status & model::kStatusWheelLift) != 0 ||
                      (out.status & model::kStatusModelReset) != 0;
    if (!unloading_limit && out.dq_max_wheel >= 0)
      d.dq_max_before_unloading_limit = std::fmax(d.dq_max_before_unloading_limit, out.dq_max);
    if (k < settle) continue;
    if (out.dq_max_wheel >= 0) d.dq_max = std::fmax(d.dq_max, out.dq_max);
    d.unloading_max = std::fmax(d.unloading_max, out.unloading_max);
    if (out.status & model::kStatusWheelLift) d.lift = true;
  }
  d.reset = v.resets() > 0;
  return d;
}

TEST(CurvingMap, TheTestGridHasNoResetCell) {
  const CurvingMap& m = shared_map();
  for (std::size_t i = 0; i < m.grid().curvature_per_m.size(); ++i)
    for (std::size_t j = 0; j < m.grid().unbalanced_mps2.size(); ++j) EXPECT_FALSE(m.cell(i, j).reset) << i << "," << j;
}

// Off-grid points (radius, cant and speed all between nodes): the map agrees with a direct run.
// Tolerance: Y/Q within 0.03 (interpolation over 0.5 m/s^2 and between curve nodes; within the
// safety margin of 0.05 of safe_speed_mps()); unloading within -0.01 / +0.05: a cell is simulated at
// its operating point's cant (nominal 150 mm, more or less where the speed needs it), not the
// case's, which moves unloading by up to ~0.035 (toward the conservative side).
TEST(CurvingMap, MatchesDirectRunsOffTheGrid) {
  const CurvingMap& m = shared_map();
  struct Case {
    double radius_m, cant_m, speed_kmh;
  };
  for (const Case c : {Case{1000, 0.120, 170}, Case{600, 0.060, 120}, Case{600, 0.150, 150}, Case{350, 0.100, 95},
                       Case{1200, 0.040, 130}}) {
    const double V = kmh_to_mps(c.speed_kmh);
    const double cant = model::cant_angle_rad(c.cant_m, 1.0 / c.radius_m);
    const CurvingPrediction p = m.predict(V, 1.0 / c.radius_m, cant);
    const Direct d = sweep_run(model::default_high_speed_vehicle(), V, c.radius_m, c.cant_m);
    const double a = CurvingMap::unbalanced_acceleration(V, 1.0 / c.radius_m, cant);
    std::printf("R %5.0f m cant %3.0f mm %3.0f km/h a %.3f: map Y/Q %.4f unl %.4f | run Y/Q %.4f unl %.4f\n",
                c.radius_m, c.cant_m * 1e3, c.speed_kmh, a, p.dq_max, p.unloading_max, d.dq_max, d.unloading_max);
    ASSERT_FALSE(d.reset);
    EXPECT_FALSE(p.wheel_lift);
    EXPECT_NEAR(p.dq_max, d.dq_max, 0.03);
    EXPECT_LT(p.unloading_max, d.unloading_max + 0.05);
    EXPECT_GT(p.unloading_max, d.unloading_max - 0.01);
  }
}

// Right-hand curves mirror left-hand ones (the map works on |kappa| and the cant's sense).
TEST(CurvingMap, RightHandCurveEqualsLeftHand) {
  const CurvingMap& m = shared_map();
  const double k = 1.0 / 700, cant = model::cant_angle_rad(0.1, k);
  const CurvingPrediction l = m.predict(40.0, k, cant);
  const CurvingPrediction r = m.predict(40.0, -k, -cant);
  EXPECT_EQ(l.dq_max, r.dq_max);
  EXPECT_EQ(l.unloading_max, r.unloading_max);
  EXPECT_EQ(m.safe_speed_mps(k, cant, 0.65, 0.6), m.safe_speed_mps(-k, -cant, 0.65, 0.6));
}

// Unloading rises with a in every curve row (a >= 0: the outer wheels take more load). (Y/Q is not
// claimed flat along a row: with the profile contact the flange's angle and friction make it grow
// with a on every curve, where the conical contact's flange spring kept it nearly constant.)
TEST(CurvingMap, UnloadingMonotoneInUnbalancedAcceleration) {
  const CurvingMap& m = shared_map();
  const auto& an = m.grid().unbalanced_mps2;
  for (std::size_t i = 1; i < m.grid().curvature_per_m.size(); ++i) {
    double dq_lo = 1e9, dq_hi = -1e9;
    for (std::size_t j = 1; j < an.size(); ++j) {
      if (an[j - 1] < 0.0) continue;
      EXPECT_GT(m.cell(i, j).unloading_max, m.cell(i, j - 1).unloading_max) << "row " << i << " a " << an[j];
    }
    for (std::size_t j = 0; j < an.size(); ++j) {
      dq_lo = std::fmin(dq_lo, m.cell(i, j).dq_max);
      dq_hi = std::fmax(dq_hi, m.cell(i, j).dq_max);
    }
    std::printf("R %5.0f m: Y/Q from %.3f to %.3f over the row\n", 1.0 / m.grid().curvature_per_m[i], dq_lo, dq_hi);
  }
  // Between nodes the prediction is monotone too (piecewise linear).
  double prev = -1.0;
  for (double v = 90.0; v <= 250.0; v += 2.0) {  // from the balance speed of 100 mm on R 800 m (83 km/h)
    const CurvingPrediction p = m.predict(kmh_to_mps(v), 1.0 / 800, model::cant_angle_rad(0.1, 1.0 / 800));
    if (p.beyond_map) break;
    EXPECT_GE(p.unloading_max, prev);
    prev = p.unloading_max;
  }
}

TEST(CurvingMap, BeyondTheMapIsUnsafe) {
  const CurvingMap& m = shared_map();
  // Above the top a row (R = 800 m, no cant, 300 km/h: a = 8.7 m/s^2).
  const CurvingPrediction p = m.predict(kmh_to_mps(300), 1.0 / 800, 0.0);
  EXPECT_TRUE(p.beyond_map);
  EXPECT_TRUE(p.wheel_lift);
  EXPECT_GE(p.dq_max, CurvingMap::kUnsafeDq);
  // Sharper than the sharpest tabulated curve.
  EXPECT_TRUE(m.predict(5.0, 1.0 / 100, 0.0).beyond_map);
  EXPECT_EQ(m.safe_speed_mps(1.0 / 100, 0.0, 0.65, 0.6), 0.0);
  // Straight track: the straight run, and the configured maximum speed as the safe speed.
  const CurvingPrediction s = m.predict(kmh_to_mps(250), 0.0, 0.0);
  EXPECT_LT(s.dq_max, 0.1);
  EXPECT_DOUBLE_EQ(m.safe_speed_mps(0.0, 0.0, 0.65, 0.6),
                   std::floor(m.grid().max_speed_mps / m.grid().speed_resolution_mps) * m.grid().speed_resolution_mps);
}

// The safe speed for the caution limits, replayed in the model: below both limits at that speed, at
// least one exceeded 10 % above.
TEST(CurvingMap, SafeSpeedReplayedInTheModel) {
  const CurvingMap& m = shared_map();
  const model::VehicleParams params = model::default_high_speed_vehicle();
  struct Case {
    double radius_m, cant_m;
  };
  for (const Case c : {Case{1000, 0.120}, Case{600, 0.0}, Case{600, 0.150}, Case{350, 0.100}}) {
    const double k = 1.0 / c.radius_m, cant = model::cant_angle_rad(c.cant_m, k);
    const double vs = m.safe_speed_mps(k, cant, 0.65, 0.6);
    ASSERT_GT(vs, 0.0);
    const CurvingPrediction at = m.predict(vs, k, cant);
    const Direct d = sweep_run(params, vs, c.radius_m, c.cant_m);
    const Direct d10 = sweep_run(params, 1.1 * vs, c.radius_m, c.cant_m);
    std::printf(
        "R %5.0f m cant %3.0f mm: safe %.1f km/h (map Y/Q %.3f unl %.3f) run Y/Q %.3f unl %.3f;"
        " +10 %%: Y/Q %.3f unl %.3f%s\n",
        c.radius_m, c.cant_m * 1e3, mps_to_kmh(vs), at.dq_max, at.unloading_max, d.dq_max, d.unloading_max, d10.dq_max,
        d10.unloading_max, d10.lift || d10.reset ? " lift" : "");
    EXPECT_LT(at.dq_max, 0.65);
    EXPECT_LT(at.unloading_max, 0.6);
    EXPECT_FALSE(d.lift || d.reset);
    EXPECT_LT(d.dq_max, 0.65);
    EXPECT_LT(d.unloading_max, 0.6);
    EXPECT_TRUE(d10.dq_max >= 0.65 || d10.unloading_max >= 0.6 || d10.lift || d10.reset);
    // Resolution: 1 km/h faster reaches a limit less the safety margin in the map.
    const double margin = m.grid().safety_margin;
    const CurvingPrediction above = m.predict(vs + kmh_to_mps(1.0), k, cant);
    EXPECT_TRUE(above.dq_max >= 0.65 - margin || above.unloading_max >= 0.6 - margin || above.wheel_lift);
  }
}

// A high-CG vehicle (carbody CG 0.5 m higher) on R = 600 m without cant, with the critical limits
// Y/Q 0.8 and the FRA unloading 0.9: unloading sets the safe speed; Y/Q stays near 0.4.
TEST(CurvingMap, UnloadingGovernsForHighCentreOfGravity) {
  model::VehicleParams params = model::default_high_speed_vehicle();
  params.carbody_cg_to_secondary_m += 0.5;
  CurvingMapGrid g;
  g.curvature_per_m = {0.0, 1.0 / 600};
  g.unbalanced_mps2 = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.25, 3.5};
  const CurvingMap m = build(params, g, 2);
  const double vs = m.safe_speed_mps(1.0 / 600, 0.0, 0.8, 0.9);
  const CurvingPrediction p = m.predict(vs, 1.0 / 600, 0.0);
  const Direct d = sweep_run(params, vs, 600.0, 0.0);
  const Direct d10 = sweep_run(params, 1.1 * vs, 600.0, 0.0);
  std::printf(
      "high CG, R 600 m no cant: safe %.1f km/h, map Y/Q %.3f unl %.3f; run Y/Q %.3f unl %.3f;"
      " +10 %%: Y/Q %.3f unl %.3f lift %d reset %d\n",
      mps_to_kmh(vs), p.dq_max, p.unloading_max, d.dq_max, d.unloading_max, d10.dq_max, d10.unloading_max, d10.lift,
      d10.reset);
  for (std::size_t j = 0; j < g.unbalanced_mps2.size(); ++j)
    std::printf("  a %.2f: Y/Q %.3f unl %.3f%s\n", g.unbalanced_mps2[j], m.cell(1, j).dq_max,
                m.cell(1, j).unloading_max, m.cell(1, j).reset ? " (overturned)" : "");
  ASSERT_GT(vs, 0.0);
  EXPECT_GT(p.unloading_max, 0.8);  // close to the unloading limit (less the margin) ...
  EXPECT_LT(p.dq_max, 0.6);         // ... while Y/Q is far from 0.8
  EXPECT_LT(d.unloading_max, 0.9);
  EXPECT_LT(d.dq_max, 0.8);
  EXPECT_FALSE(d.lift || d.reset);
  EXPECT_TRUE(d10.unloading_max >= 0.9 || d10.lift || d10.reset);
  // Unloading governs: 10 % faster the unloading limit is reached while Y/Q is still below 0.8
  // (once the inner wheels lift and the vehicle tips, the outer flange's Y/Q follows).
  EXPECT_LT(d10.dq_max_before_unloading_limit, 0.8);
}

TEST(CurvingMap, DeterministicOverThreadCounts) {
  CurvingMapGrid g;
  g.curvature_per_m = {0.0, 1.0 / 800, 1.0 / 400};
  g.unbalanced_mps2 = {1.0, 2.5};
  const model::VehicleParams params = model::default_high_speed_vehicle();
  const CurvingMap one = build(params, g, 1);
  const CurvingMap two = build(params, g, 2);
  ASSERT_EQ(one.cell_count(), two.cell_count());
  for (std::size_t i = 0; i < one.cell_count(); ++i) {
    const CurvingCell& a = one.cell(i / g.unbalanced_mps2.size(), i % g.unbalanced_mps2.size());
    const CurvingCell& b = two.cell(i / g.unbalanced_mps2.size(), i % g.unbalanced_mps2.size());
    EXPECT_EQ(std::memcmp(&a.dq_max, &b.dq_max, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a.unloading_max, &b.unloading_max, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a.speed_mps, &b.speed_mps, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a.cant_rad, &b.cant_rad, sizeof(double)), 0);
    EXPECT_EQ(a.wheel_lift, b.wheel_lift);
    EXPECT_EQ(a.reset, b.reset);
    EXPECT_EQ(a.run_s, b.run_s);
  }
  const double s1 = one.safe_speed_mps(1.0 / 600, 0.05, 0.65, 0.6);
  const double s2 = two.safe_speed_mps(1.0 / 600, 0.05, 0.65, 0.6);
  EXPECT_EQ(std::memcmp(&s1, &s2, sizeof(double)), 0);
}

TEST(CurvingMap, RejectsBadGrids) {
  CurvingMapGrid g;
  g.curvature_per_m = {1.0 / 800};
  g.unbalanced_mps2 = {0.0, 1.0};
  const tools::CurvingMapBuild b = tools::build_curving_map(model::default_high_speed_vehicle(), g, {}, 1);
  EXPECT_FALSE(b.ok());
  EXPECT_NE(b.error.find("curvature nodes starting at 0"), std::string::npos) << b.error;
  EXPECT_EQ(CurvingMap(g).cell_count(), 0U);  // an unusable grid gives an empty map: nothing is safe
  EXPECT_TRUE(CurvingMap(g).predict(30.0, 1.0 / 800, 0.0).beyond_map);
}

}  // namespace
}  // namespace derail::monitor
