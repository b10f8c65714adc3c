// Convergence of the fixed-step RK4: fourth order on a closed-form ODE and on the full model with
// the conical contact; with the profile contact's piecewise-linear table, lower (below).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/rk4.hpp"
#include "derail/model/vehicle_dynamics.hpp"

using namespace derail::model;

namespace {
double observed_order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }
}  // namespace

TEST(Rk4, DampedOscillatorConvergesAtOrder4Within0p2) {
  // x'' + 2 z w x' + w^2 x = 0, closed form known.
  const double w = 10.0, zeta = 0.1, T = 1.0;
  auto f = [&](double, const Eigen::Matrix<double, 2, 1>& x, Eigen::Matrix<double, 2, 1>& xd) {
    xd[0] = x[1];
    xd[1] = -w * w * x[0] - 2.0 * zeta * w * x[1];
  };
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  const double exact = std::exp(-zeta * w * T) * (std::cos(wd * T) + zeta * w / wd * std::sin(wd * T));
  double prev = 0.0;
  for (int n : {50, 100, 200, 400}) {
    Eigen::Matrix<double, 2, 1> x{1.0, 0.0};
    Rk4Workspace<2> work;
    for (int k = 0; k < n; ++k) rk4_step<2>(f, k * T / n, T / n, x, work);
    const double err = std::abs(x[0] - exact);
    if (prev > 0.0) {
      EXPECT_NEAR(observed_order(prev, err), 4.0, 0.2) << "n " << n;
    }
    prev = err;
  }
}

namespace {
// The full model from 2 mm wheelset offsets over 50 ms (80 m/s, R = 5000 m) with 40, 80 and 160
// steps against 4096: {the error at 80 steps (the model's own 0.625 ms), the observed order between
// 40 and 80, between 80 and 160}.
std::array<double, 3> full_model_orders(const VehicleParams& p) {
  const VehicleDynamics d(p);
  const TrackFrame frame = TrackFrame::from(TrackInput::uniform(80.0, 1.0 / 5000.0, 0.0));
  auto f = [&](double t, const StateVector& x, StateVector& xd) { d.derivative(frame, t, x, xd); };
  StateVector x0 = StateVector::Zero();
  for (int i = 0; i < kWheelsets; ++i) x0[dof_index(VehicleState::wheelset(i), Dof::y)] = 2e-3;
  const double T = 0.05;
  auto run = [&](int n) {
    StateVector x = x0;
    Rk4Workspace<kStates> work;
    for (int k = 0; k < n; ++k) rk4_step<kStates>(f, k * T / n, T / n, x, work);
    return x;
  };
  const StateVector reference = run(4096);
  const double e40 = (run(40) - reference).cwiseAbs().maxCoeff();
  const double e80 = (run(80) - reference).cwiseAbs().maxCoeff();
  const double e160 = (run(160) - reference).cwiseAbs().maxCoeff();
  return {e80, observed_order(e40, e80), observed_order(e80, e160)};
}

// The same run's largest position error (m, rad) with 40, 80, 160 and 320 steps.
std::array<double, 4> full_model_position_errors(const VehicleParams& p) {
  const VehicleDynamics d(p);
  const TrackFrame frame = TrackFrame::from(TrackInput::uniform(80.0, 1.0 / 5000.0, 0.0));
  auto f = [&](double t, const StateVector& x, StateVector& xd) { d.derivative(frame, t, x, xd); };
  StateVector x0 = StateVector::Zero();
  for (int i = 0; i < kWheelsets; ++i) x0[dof_index(VehicleState::wheelset(i), Dof::y)] = 2e-3;
  const double T = 0.05;
  auto run = [&](int n) {
    StateVector x = x0;
    Rk4Workspace<kStates> work;
    for (int k = 0; k < n; ++k) rk4_step<kStates>(f, k * T / n, T / n, x, work);
    return x;
  };
  const StateVector reference = run(4096);
  std::array<double, 4> e{};
  const std::array<int, 4> steps{40, 80, 160, 320};
  for (std::size_t i = 0; i < steps.size(); ++i) e[i] = (run(steps[i]) - reference).head<kDof>().cwiseAbs().maxCoeff();
  return e;
}
}  // namespace

TEST(Rk4, FullModelConvergesAtOrder4Within0p3WithTheConicalContact) {
  VehicleParams p = default_high_speed_vehicle();
  p.creep_law = CreepLaw::linear;  // smooth right-hand side (no saturation, no flange at 2 mm)
  p.contact_model = ContactModel::conical;
  const std::array<double, 3> order = full_model_orders(p);
  EXPECT_NEAR(order[1], 4.0, 0.3) << "n 80";
  EXPECT_NEAR(order[2], 4.0, 0.3) << "n 160";
}

// The profile contact's right-hand side is continuous but not smooth: the table is linear between
// rows 0.05 mm apart (its slope jumps at every row a wheel crosses), a patch takes load within
// micrometres once its gap closes on the stiff Hertz layer, and the spin balance weighs patches by
// a load to the power 2/3. RK4 then keeps no clean order; what is claimed is the accuracy: over
// this 50 ms transient (heuristic creep, as the model runs) every position stays within 5 um of a
// 4096-step reference at the model's own step and at the coarser and finer ones tried, and with a
// quarter of the model's step within 1 um.
TEST(Rk4, FullModelWithTheProfileContactWithin5MicrometresAtTheModelsStep) {
  VehicleParams p = default_high_speed_vehicle();
  const std::array<double, 4> error = full_model_position_errors(p);
  for (double e : error) EXPECT_LT(e, 5e-6);
  EXPECT_LT(error[3], 1e-6) << "320 steps";
}
