// The dampers see the rate of change of the curve terms (a transition): with every body at rest in
// its own track frame on straight track whose curvature grows at kappa' (and cant at c'), the
// secondary longitudinal dampers see the relative yaw rate kappa' l_b of each bogie's frame and give
// it the yaw moment -2 c_sx b_s^2 kappa' l_b (the carbody the opposite, fore and aft cancelling on
// it); the secondary lateral dampers see the versine's rate kappa' l_b^2 / 2 and push each bogie
// with -2 c_sy kappa' l_b^2 / 2 less the twist's share. Closed forms against the model's
// accelerations within 1e-9 relative; both vanish without the rates.
#include <gtest/gtest.h>

#include <cmath>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle_dynamics.hpp"

using namespace derail::model;

TEST(CurveRateDamping, BogieYawMomentFromTheSecondaryDampersIsMinus2CsxBs2KappaRateLbWithin1e9) {
  VehicleParams p = default_high_speed_vehicle();
  p.contact_model = ContactModel::conical;
  const VehicleDynamics d(p);
  const double kappa_rate = 1e-4;  // 1/(m s): 1/1500 m reached in 6.7 s
  const TrackFrame frame = TrackFrame::from(TrackInput::uniform(0.0, 0.0, 0.0, kappa_rate, 0.0));
  StateVector x, xdot;
  x.setZero();
  d.derivative(frame, 0.0, x, xdot);
  const double lb = p.half_bogie_spacing_m, bs = p.secondary_lateral_semi_spacing_m;
  for (int j = 0; j < 2; ++j) {
    const int bogie = bogie_body(j);
    const double ds = j == 0 ? lb : -lb;  // the bogie's position ahead of the carbody
    const double moment = -2.0 * p.secondary_cx_Ns_per_m * bs * bs * kappa_rate * ds;
    const double yaw_acc = xdot[kDof + body_offset(bogie) + 4];
    EXPECT_NEAR(yaw_acc, moment / p.bogie_yaw_inertia_kgm2, 1e-9 * std::fabs(moment / p.bogie_yaw_inertia_kgm2));
    const double lateral = -2.0 * p.secondary_cy_Ns_per_m * 0.5 * kappa_rate * ds * ds;
    EXPECT_NEAR(xdot[kDof + body_offset(bogie)], lateral / p.bogie_mass_kg,
                1e-9 * std::fabs(lateral / p.bogie_mass_kg));
  }
  EXPECT_NEAR(xdot[kDof + 4], 0.0, 1e-12);  // the carbody: fore and aft cancel

  // Held curvature (no rate): the dampers see nothing, the state stays at rest.
  d.derivative(TrackFrame::from(TrackInput::uniform(0.0, 0.0, 0.0)), 0.0, x, xdot);
  EXPECT_EQ(xdot.cwiseAbs().maxCoeff(), 0.0);
}

TEST(CurveRateDamping, TwistRateLoadsTheVerticalSecondaryDampersAntisymmetrically) {
  // A cant rate differs between the wheelsets' track points only through the twist along the
  // vehicle; with the same rate everywhere the frames roll together and no damper sees it.
  VehicleParams p = default_high_speed_vehicle();
  p.contact_model = ContactModel::conical;
  const VehicleDynamics d(p);
  StateVector x, xdot;
  x.setZero();
  d.derivative(TrackFrame::from(TrackInput::uniform(0.0, 0.0, 0.0, 0.0, 0.01)), 0.0, x, xdot);
  EXPECT_EQ(xdot.cwiseAbs().maxCoeff(), 0.0);
  TrackInput twisting = TrackInput::uniform(0.0, 0.0, 0.0);
  twisting.at[0].cant_rate_radps = 0.01;  // the leading wheelset's track point rolls, the others do not
  d.derivative(TrackFrame::from(twisting), 0.0, x, xdot);
  EXPECT_GT(xdot.cwiseAbs().maxCoeff(), 0.0);
}
