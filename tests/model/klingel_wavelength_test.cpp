// A free coned wheelset (no suspension) rolling slowly on straight track oscillates kinematically
// with Klingel's wavelength 2 pi sqrt(r0 a / lambda): within 3 % at the default conicity 0.05.
// On knife-edge rails the wheelset also rolls with its lateral shift (phi = lambda y / a), and the
// roll rate moves the contact point (the r0 phi' term of the lateral creepage), which lengthens the
// wavelength by sqrt(1 + r0 lambda / a): 1.5 % at lambda = 0.05, 4.4 % at 0.15. With that factor
// the wavelength matches within 0.5 % at both conicities.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/rk4.hpp"
#include "derail/model/vehicle_dynamics.hpp"
#include "derail/model/wheel_rail_contact.hpp"
#include "reference/closed_form.hpp"

using namespace derail::model;

namespace {
// State: y, z, roll, yaw and their rates.
using WsState = Eigen::Matrix<double, 8, 1>;

struct FreeWheelset {
  ContactParams c;
  double mass, roll_inertia, yaw_inertia, speed;
  void operator()(double, const WsState& x, WsState& xdot) const {
    const WheelsetMotion m{x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]};
    const WheelsetContact w = wheelset_contact(c, m, TrackPoint{}, speed, 0.0);
    xdot.head<4>() = x.tail<4>();
    xdot[4] = w.force_y_N / mass;
    xdot[5] = w.force_z_N / mass;
    xdot[6] = w.moment_x_Nm / roll_inertia;
    xdot[7] = w.moment_z_Nm / yaw_inertia;
  }
};
}  // namespace

class KlingelWavelength : public ::testing::TestWithParam<double> {};

TEST_P(KlingelWavelength, FreeWheelsetMatchesKlingelWithin3PercentAndRollCorrectedWithin0p5Percent) {
  VehicleParams p = default_high_speed_vehicle();
  p.creep_law = CreepLaw::linear;
  p.conicity = GetParam();
  const VehicleDynamics d(p);
  const double speed = 10.0;
  FreeWheelset ws{d.contact_params(), p.wheelset_mass_kg, p.wheelset_roll_inertia_kgm2, p.wheelset_yaw_inertia_kgm2,
                  speed};
  const double klingel =
      derail::reference::klingel_wavelength_m(p.wheel_radius_m, p.half_contact_spacing_m, p.conicity);
  const double with_roll = klingel * std::sqrt(1.0 + p.wheel_radius_m * p.conicity / p.half_contact_spacing_m);

  WsState x = WsState::Zero();
  x[0] = 1e-3;
  Rk4Workspace<8> work;
  const double h = 2.5e-4;
  std::vector<double> upward_crossings_m;
  double t = 0.0;
  while (upward_crossings_m.size() < 5 && t < 20.0) {
    const double y_before = x[0];
    rk4_step<8>(ws, t, h, x, work);
    t += h;
    if (y_before < 0.0 && x[0] >= 0.0) {
      const double frac = y_before / (y_before - x[0]);
      upward_crossings_m.push_back(speed * (t - h + frac * h));
    }
  }
  ASSERT_GE(upward_crossings_m.size(), 3u);
  for (std::size_t i = 1; i < upward_crossings_m.size(); ++i) {
    const double wavelength = upward_crossings_m[i] - upward_crossings_m[i - 1];
    if (p.conicity <= 0.05) {
      EXPECT_NEAR(wavelength, klingel, 0.03 * klingel) << "cycle " << i;
    }
    EXPECT_NEAR(wavelength, with_roll, 0.005 * with_roll) << "cycle " << i << ", conicity " << p.conicity;
  }
}

INSTANTIATE_TEST_SUITE_P(Conicities, KlingelWavelength, ::testing::Values(0.05, 0.15));
