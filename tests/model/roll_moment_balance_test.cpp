// Gravity through lateral shifts: on a steady curve the whole vehicle is in roll equilibrium about
// the track centre line, so the rails' vertical loads balance the overturning moment of the
// pseudo-forces and the moment of every body's weight where the body is:
//
//   sum_k Q_k Y_k = sum_i m_i g_eff Y_i + sum_i H_i F_y,i - 4 H_spin V kappa
//
// (statics of the whole vehicle about the carbody's track point at rail level; Y the lateral
// position there: a body's own shift plus its track point's versine kappa x^2 / 2, a contact point's
// s a plus its wheelset's versine; H_i the CG height; F_y,i = m_i (g sin c - V^2 kappa cos c);
// g_eff = g cos c + V^2 kappa sin c; the spinning wheelsets' gyroscopic moment). Checked within
// 0.5 % of the overturning moment, on the conical contact (contact points exactly at +-a).
//
// The weights' part (the carbody against its bump stops, every body's versine on the curve) is
// what the preload terms of the lateral shifts and the wheelsets' -y Q roll moment carry; the test
// also shows that it matters here: leaving it out of the balance misses by more than five times
// the tolerance (at 250 km/h on R 1500 m with 150 mm cant: 5.8 kN on the mean inner-wheel load,
// 12 % of the static load).
#include <gtest/gtest.h>

#include <cmath>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"

using namespace derail::model;

TEST(RollMomentBalance, SteadyCurveLoadsBalanceTheWeightsWhereTheBodiesAreWithinHalfAPercent) {
  VehicleParams p = default_high_speed_vehicle();
  p.contact_model = ContactModel::conical;
  Vehicle v(p);
  const double V = kmh_to_mps(250.0), kappa = 1.0 / 1500.0, cant = cant_angle_rad(0.15, kappa);
  const int ramp_ticks = 600;
  for (int t = 0; t < 3000; ++t) {
    const double f = t < ramp_ticks ? static_cast<double>(t) / ramp_ticks : 1.0;
    v.step(TrackInput::uniform(V, f * kappa, f * cant));
  }
  const TickOutput& out = v.output();
  ASSERT_EQ(out.status & (kStatusWheelLift | kStatusModelReset), 0);
  ASSERT_EQ(v.resets(), 0) << "a reset on the way would leave a state that is not the curve's";
  const SuspensionTopology& topo = v.dynamics().topology();
  const std::array<double, kBodies> mass{p.carbody_mass_kg,  p.bogie_mass_kg,    p.bogie_mass_kg,   p.wheelset_mass_kg,
                                         p.wheelset_mass_kg, p.wheelset_mass_kg, p.wheelset_mass_kg};
  const double cc = std::cos(cant), sc = std::sin(cant);
  const double g_eff = kGravity_mps2 * cc + V * V * kappa * sc;
  const double versine = 0.5 * kappa;  // times x^2

  double loads = 0.0, loads_without_shifts = 0.0;
  for (int ws = 0; ws < kWheelsets; ++ws) {
    const double x = topo.body_x_m[static_cast<unsigned>(wheelset_body(ws))];
    for (int side = 0; side < kSides; ++side) {
      const double q = out.wheel[static_cast<unsigned>(wheel_index(ws, side))].Q_N;
      const double y_contact = side_sign(side) * p.half_contact_spacing_m;
      loads += q * (versine * x * x + y_contact);
      loads_without_shifts += q * y_contact;
    }
  }
  double weights = 0.0, overturning = 0.0;
  for (int b = 0; b < kBodies; ++b) {
    const unsigned ub = static_cast<unsigned>(b);
    const int o = body_offset(b);
    const double x = topo.body_x_m[ub];
    const double y = v.state().q[o], z = v.state().q[o + 1];
    weights += mass[ub] * g_eff * (y + versine * x * x);
    overturning += (topo.body_height_m[ub] + z) * mass[ub] * (kGravity_mps2 * sc - V * V * kappa * cc);
  }
  const double gyroscopic = 4.0 * p.wheelset_spin_inertia_kgm2 * V / p.wheel_radius_m * V * kappa;
  const double residual = loads - (weights + overturning - gyroscopic);
  const double tolerance = 0.005 * std::fabs(overturning);
  EXPECT_LT(std::fabs(residual), tolerance) << "loads " << loads << " weights " << weights << " overturning "
                                            << overturning << " gyroscopic " << gyroscopic << " N m";
  // Without the weights' lateral positions (and the contacts' versines) the balance would be off:
  const double residual_without = loads_without_shifts - (overturning - gyroscopic);
  EXPECT_GT(std::fabs(residual_without), 5.0 * tolerance);
  // Its share of the mean inner-wheel load: the moment over 4 axles times 2a.
  const double inner_shift_N = std::fabs(residual_without - residual) / (8.0 * p.half_contact_spacing_m);
  RecordProperty("inner_wheel_load_from_lateral_shifts_N", std::to_string(inner_shift_N));
}
