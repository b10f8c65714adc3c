// Steady curving: the net lateral force of the rails on the vehicle, sum over axles of (Y_R - Y_L),
// equals total mass x unbalanced lateral acceleration (V^2 kappa cos phi - g sin phi) within 2 %,
// and vanishes at the balance speed, with either contact model (profile: the built-in S1002 on
// 60E1; conical). The curve is entered through a 10 s transition and the force
// averaged over the last 10 s of 40: with heuristic creep the default vehicle runs a flange-contact
// limit cycle on R = 6000 m without cant from about 280 km/h, and the balance holds on average
// (the mean of a bounded motion's accelerations is zero).
#include <gtest/gtest.h>

#include <cmath>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "reference/closed_form.hpp"
#include "support/model_runs.hpp"

using namespace derail::model;
namespace ref = derail::reference;

namespace {
double net_lateral_N(const TickOutput& out) {
  double f = 0.0;
  for (int i = 0; i < kWheelsets; ++i) {
    f += out.wheel[static_cast<unsigned>(wheel_index(i, 1))].Y_N -
         out.wheel[static_cast<unsigned>(wheel_index(i, 0))].Y_N;
  }
  return f;
}
}  // namespace

struct CurvingCase {
  double speed_kmh, radius_m, cant_mm;
  CreepLaw law;
  ContactModel contact = ContactModel::profile;
};

class QuasiStaticCurving : public ::testing::TestWithParam<CurvingCase> {};

TEST_P(QuasiStaticCurving, NetRailForceEqualsMassTimesUnbalancedAccelerationWithin2Percent) {
  const CurvingCase c = GetParam();
  VehicleParams p = default_high_speed_vehicle();
  p.creep_law = c.law;
  p.contact_model = c.contact;
  Vehicle v(p);
  const double kappa = 1.0 / c.radius_m;
  const double cant = cant_angle_rad(c.cant_mm * 1e-3, kappa);
  const double V = kmh_to_mps(c.speed_kmh);
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 8000; ++k) {
    const double ramp = k < 2000 ? k / 2000.0 : 1.0;
    const TickOutput& out = v.step(TrackInput::uniform(V, ramp * kappa, ramp * cant));
    ASSERT_EQ(out.status & (kStatusModelReset | kStatusWheelLift), 0);
    if (k >= 6000) {
      sum += net_lateral_N(out);
      ++n;
    }
  }
  const double expected = v.dynamics().total_mass_kg() * ref::unbalanced_lateral_acceleration_mps2(V, kappa, cant);
  const double got = sum / n;
  // Sign: on a left-hand curve above balance speed the rails push the vehicle to the left (+).
  EXPECT_NEAR(got, expected, 0.02 * std::abs(expected)) << "V " << c.speed_kmh << " R " << c.radius_m;
}

INSTANTIATE_TEST_SUITE_P(
    Curves, QuasiStaticCurving,
    ::testing::Values(CurvingCase{150, 6000, 0, CreepLaw::heuristic}, CurvingCase{300, 6000, 0, CreepLaw::heuristic},
                      CurvingCase{300, 6000, 0, CreepLaw::linear}, CurvingCase{400, 6000, 150, CreepLaw::heuristic},
                      CurvingCase{150, 6000, 150, CreepLaw::heuristic}, CurvingCase{200, 2000, 100, CreepLaw::linear},
                      CurvingCase{230, 1200, 150, CreepLaw::heuristic}, CurvingCase{300, -6000, 0, CreepLaw::heuristic},
                      CurvingCase{300, 6000, 0, CreepLaw::heuristic, ContactModel::conical},
                      CurvingCase{230, 1200, 150, CreepLaw::heuristic, ContactModel::conical},
                      CurvingCase{200, 2000, 100, CreepLaw::linear, ContactModel::conical}));

TEST(QuasiStaticCurving, NetRailForceVanishesAtBalanceSpeedWithin0p2PercentOfWeight) {
  const double R = 6000.0;
  const double cant = cant_angle_rad(0.150, 1.0 / R);
  const double V = ref::balance_speed_mps(R, cant);
  EXPECT_NEAR(mps_to_kmh(V), 277.0, 2.0);  // V^2 = g R tan(phi): 277 km/h (docs/physics.md, closed-form checks)
  for (const ContactModel contact : {ContactModel::profile, ContactModel::conical}) {
    VehicleParams p = default_high_speed_vehicle();
    p.contact_model = contact;
    Vehicle v(p);
    const TickOutput out = derail::test::run_for(v, TrackInput::uniform(V, 1.0 / R, cant), 20.0);
    const double weight = v.dynamics().total_mass_kg() * ref::kGravity_mps2;
    EXPECT_NEAR(net_lateral_N(out), 0.0, 2e-3 * weight);
  }
}
