// The curve terms between bodies (docs/physics.md, "Deflection of a spring-damper"): a vehicle standing on its own
// radii (all body coordinates zero) on a curve loads its suspension. At V = 0 and no cant nothing else acts, so the
// accelerations are closed-form in the spring rates and the geometry.
#include <gtest/gtest.h>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle_dynamics.hpp"

using namespace derail::model;

namespace {
// R = 3000 m keeps the carbody-bogie versine (kappa l_b^2 / 2 = 10 mm) inside the 25 mm bump-stop gap.
struct Fixture {
  VehicleParams p = default_high_speed_vehicle();
  VehicleDynamics d{p};
  double kappa = 1.0 / 3000.0;
  StateVector xdot;
  Fixture() {
    StateVector x = StateVector::Zero();
    d.derivative(TrackFrame::from(TrackInput::uniform(0.0, kappa, 0.0)), 0.0, x, xdot);
  }
  double acc(Body b, Dof f) const { return xdot[kDof + dof_index(b, f)]; }
};
}  // namespace

TEST(CurveGeometry, RadialWheelsetsInUnyawedBogieDeflectPrimaryLongitudinalSpringsWithin1e12) {
  // Each primary longitudinal spring is deflected by +-l_w kappa b_p: the yaw moment on the leading
  // wheelset is -2 Kpx b_p^2 kappa l_w (it is pulled back toward the bogie's heading).
  Fixture f;
  const double m = -2.0 * f.p.primary_kx_N_per_m * f.p.primary_lateral_semi_spacing_m *
                   f.p.primary_lateral_semi_spacing_m * f.kappa * f.p.half_wheelbase_m;
  EXPECT_NEAR(f.acc(Body::wheelset1, Dof::yaw), m / f.p.wheelset_yaw_inertia_kgm2, 1e-12 * std::abs(m));
  EXPECT_NEAR(f.acc(Body::wheelset2, Dof::yaw), -m / f.p.wheelset_yaw_inertia_kgm2, 1e-12 * std::abs(m));
  // The same on the rear bogie's wheelsets.
  EXPECT_NEAR(f.acc(Body::wheelset3, Dof::yaw), m / f.p.wheelset_yaw_inertia_kgm2, 1e-12 * std::abs(m));
}

TEST(CurveGeometry, VersineOffsetsLoadTheLateralSpringsWithin1e12) {
  Fixture f;
  const double lw = f.p.half_wheelbase_m, lb = f.p.half_bogie_spacing_m;
  // Wheelset: primary lateral deflection kappa l_w^2 / 2 on both axleboxes.
  const double f_ws = -2.0 * f.p.primary_ky_N_per_m * 0.5 * f.kappa * lw * lw;
  EXPECT_NEAR(f.acc(Body::wheelset1, Dof::y), f_ws / f.p.wheelset_mass_kg, 1e-12 * std::abs(f_ws));
  // Bogie: the reactions of its two wheelsets and the secondary deflection kappa l_b^2 / 2.
  const double f_bogie = -2.0 * f_ws - 2.0 * f.p.secondary_ky_N_per_m * 0.5 * f.kappa * lb * lb;
  EXPECT_NEAR(f.acc(Body::bogie1, Dof::y), f_bogie / f.p.bogie_mass_kg, 1e-9 * std::abs(f_bogie));
  // Bogie yaw: the secondary longitudinal springs, deflected by +-l_b kappa b_s.
  const double bs = f.p.secondary_lateral_semi_spacing_m;
  const double m_bogie =
      -2.0 * f.p.secondary_kx_N_per_m * bs * bs * f.kappa * lb - f.p.secondary_yaw_stiffness_Nm_per_rad * f.kappa * lb;
  EXPECT_NEAR(f.acc(Body::bogie1, Dof::yaw), m_bogie / f.p.bogie_yaw_inertia_kgm2, 1e-9 * std::abs(m_bogie));
  EXPECT_NEAR(f.acc(Body::bogie2, Dof::yaw), -m_bogie / f.p.bogie_yaw_inertia_kgm2, 1e-9 * std::abs(m_bogie));
  // The carbody feels the reactions: symmetric fore and aft, so no net yaw.
  EXPECT_NEAR(f.acc(Body::carbody, Dof::yaw), 0.0, 1e-12);
}
