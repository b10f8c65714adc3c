// The offline analysis tools: sweeps independent of the thread count, the paper's figure set-ups,
// and the linear critical speed against Wickens' closed form for a single suspended wheelset.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/model/wheel_rail_contact.hpp"
#include "derail/tools/critical_speed.hpp"
#include "derail/tools/irregularity_choice.hpp"
#include "derail/tools/paper_figures.hpp"
#include "derail/tools/speed_sweep.hpp"
#include "reference/closed_form.hpp"

using namespace derail;
using namespace derail::tools;

TEST(SpeedSweep, ResultsDoNotDependOnTheThreadCount) {
  SweepPlan plan;
  plan.from_kmh = 200;
  plan.to_kmh = 400;
  plan.step_kmh = 100;
  plan.creep = "both";
  plan.vary = model::VariedParameter::Kpz;
  TrackCase track;
  track.radius_m = -3000.0;
  track.cant_mm = 100.0;
  track.transition_s = 1.0;
  track.settle_s = 2.0;
  track.window_s = 1.0;
  const auto cases = plan_sweep(plan, model::default_high_speed_vehicle());
  ASSERT_EQ(cases.size(), 12u);  // 3 speeds x 2 variants x 2 laws
  const std::string one = sweep_csv(run_sweep(cases, track, 1));
  const std::string two = sweep_csv(run_sweep(cases, track, 2));
  const std::string three = sweep_csv(run_sweep(cases, track, 3));
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
  EXPECT_EQ(one.substr(0, one.find('\n')),
            "speed_kmh,variant,creep,leading_outer_dq_max,leading_outer_dq_rms,dq_max,dq_max_wheel,sum_y_max_kN,"
            "unloading_max,unloading_max_wheel,flange_contact_share,wheel_lift_share,model_resets,model_reset_at_s");
  // Right-hand curve: the leading outer wheel is 1L, and Y/Q grows with speed there.
  const auto r = run_sweep(cases, track, 2);
  // Compared on the hard primary: with the soft one (50 kN/m) the vehicle leaves the rails from
  // 300 km/h (1.7 m/s2 unbalanced), cases that are invalid and whose numbers are no result.
  ASSERT_TRUE(r[2].valid());
  ASSERT_TRUE(r[10].valid());
  EXPECT_FALSE(r[8].valid());
  EXPECT_LT(r[2].leading_outer_dq_max, r[10].leading_outer_dq_max);
}

// A case whose vehicle leaves the rails (300 km/h into R 700 m with 100 mm cant) is invalid: it
// stops at the reset, says when, and its CSV row carries the time.
TEST(SpeedSweep, ACaseWhoseModelResetIsInvalidAndSaysWhen) {
  SweepCase c;
  c.speed_kmh = 300.0;
  c.params = model::default_high_speed_vehicle();
  TrackCase track;
  track.radius_m = 700.0;
  track.cant_mm = 100.0;
  track.transition_s = 1.0;
  track.settle_s = 3.0;
  track.window_s = 1.0;
  const SweepResult r = run_sweep_case(c, track);
  EXPECT_FALSE(r.valid());
  EXPECT_GT(r.model_reset_at_s, 0.0);
  EXPECT_LE(r.model_reset_at_s, 4.0);
  EXPECT_EQ(r.resets, 1);
  const std::string csv = sweep_csv({r});
  EXPECT_NE(csv.find(fmt::format(",1,{:.3f}\n", r.model_reset_at_s)), std::string::npos) << csv;
  c.speed_kmh = 100.0;  // the control: slowly, the curve is run through
  const SweepResult ok = run_sweep_case(c, track);
  EXPECT_TRUE(ok.valid());
  EXPECT_NE(sweep_csv({ok}).find(",0,none\n"), std::string::npos);
}

TEST(PaperFigures, SetUps) {
  EXPECT_FALSE(paper_figure(4).has_value());
  const auto f5 = paper_figure(5);
  ASSERT_TRUE(f5.has_value());
  EXPECT_FALSE(f5->plan.vary.has_value());
  EXPECT_EQ(f5->track.radius_m, 6000.0);
  EXPECT_EQ(f5->plan.from_kmh, 150.0);
  EXPECT_EQ(f5->plan.to_kmh, 600.0);
  EXPECT_EQ(paper_figure(6)->plan.vary, model::VariedParameter::Csy);
  EXPECT_EQ(paper_figure(7)->plan.vary, model::VariedParameter::Csz);
  EXPECT_EQ(paper_figure(8)->plan.vary, model::VariedParameter::Kpy);
  EXPECT_EQ(paper_figure(9)->plan.vary, model::VariedParameter::Kpz);
}

namespace {
// The Wickens check (docs/physics.md, closed-form checks): one wheelset (m 1750 kg, I_z 1000 kg m^2) held to a fixed
// frame by lateral stiffness k_y and yaw stiffness k_psi (2 MN/m, 2 MN m/rad), r0 0.43 m, a 0.75 m, on the model's own
// wheel-rail contact (linear creep, no gyroscopic terms in the formula).
struct SuspendedWheelset {
  model::ContactParams contact;
  double m = 1750.0, Ix = 1000.0, Iz = 1000.0, k_y = 2e6, k_psi = 2e6;
  using State = Eigen::Matrix<double, 8, 1>;
  State derivative(const State& x, double speed_mps) const {
    const model::WheelsetMotion w{x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]};
    const model::WheelsetContact c = model::wheelset_contact(contact, w, model::TrackPoint{}, speed_mps, 0.0);
    State d;
    d.head<4>() = x.tail<4>();
    d[4] = (c.force_y_N - k_y * x[0]) / m;
    d[5] = c.force_z_N / m;
    d[6] = c.moment_x_Nm / Ix;
    d[7] = (c.moment_z_Nm - k_psi * x[3]) / Iz;
    return d;
  }
  double least_damped_real(double speed_kmh) const {
    Eigen::Matrix<double, 8, 8> J;
    for (int j = 0; j < 8; ++j) {
      State xp = State::Zero(), xm = State::Zero();
      xp[j] = 1e-7;
      xm[j] = -1e-7;
      J.col(j) = (derivative(xp, speed_kmh / 3.6) - derivative(xm, speed_kmh / 3.6)) / 2e-7;
    }
    const Eigen::VectorXcd e = Eigen::EigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(J)).eigenvalues();
    double best = -1e300;
    for (int i = 0; i < e.size(); ++i) {
      if (e[i].imag() > 0.1) best = std::fmax(best, e[i].real());
    }
    return best;
  }
};
}  // namespace

TEST(CriticalSpeed, SuspendedWheelsetMatchesWickensWithin2Percent) {
  const double m = 1750.0, Iz = 1000.0, k = 2e6, r0 = 0.43, a = 0.75, lambda = 0.05;
  const double vc = std::sqrt(r0 * a * (k + k * a * a) / (lambda * (Iz + m * a * a)));
  EXPECT_NEAR(vc * 3.6, 363.0, 5.0);  // the closed form's figure
  model::VehicleParams p = model::default_high_speed_vehicle();
  p.wheel_radius_m = r0;
  p.half_contact_spacing_m = a;
  p.conicity = lambda;
  p.creep_law = model::CreepLaw::linear;
  SuspendedWheelset ws{model::ContactParams::from(p, 70e3)};
  const auto speed = first_unstable_speed_kmh([&](double v) { return ws.least_damped_real(v); }, {50.0, 800.0, 0.5});
  ASSERT_TRUE(speed.has_value());
  // The closed form is the large-creep limit without the roll DOF, spin creep or the cone's
  // gravitational stiffness, all of which the model has.
  std::printf("suspended wheelset: linear critical speed %.1f km/h, Wickens %.1f km/h\n", *speed, vc * 3.6);
  EXPECT_NEAR(*speed, vc * 3.6, 0.02 * vc * 3.6);
}

TEST(CriticalSpeed, NominalVehicleHuntsAboveItsNonlinearCriticalSpeedOnly) {
  for (const auto contact : {model::ContactModel::profile, model::ContactModel::conical}) {
    auto p = model::default_high_speed_vehicle();
    p.contact_model = contact;
    EXPECT_FALSE(hunting_survives(p, 300.0));
    EXPECT_TRUE(hunting_survives(p, 700.0));
    // Below the linear critical speed every oscillatory lateral mode is damped (the linear
    // analysis is the conical contact's: the profile contact's centred state is a kink).
    if (contact == model::ContactModel::conical) {
      EXPECT_LT(least_damped_mode(p, 300.0).real_per_s, 0.0);
    }
  }
}

namespace {
// Largest lateral excursion of any body over ticks [from, to) of a run from a tiny disturbance.
double lateral_envelope(model::Vehicle& v, const model::TrackInput& in, int from, int to) {
  double m = 0.0;
  for (int k = 0; k < to; ++k) {
    v.step(in);
    if (k < from) continue;
    for (int b = 0; b < model::kBodies; ++b) m = std::fmax(m, std::fabs(v.state().q[model::dof_index(b, 0)]));
  }
  return m;
}
}  // namespace

TEST(CriticalSpeed, EigenvalueCrossingAgreesWithTimeDomainWithin5Percent) {
  // The hard secondary lateral damper gives the default vehicle a linear critical speed in range
  // (with the conical contact: the method is checked on a smooth contact).
  model::VehicleParams p = model::default_high_speed_vehicle();
  p.contact_model = model::ContactModel::conical;
  model::apply_variant(p, model::VariedParameter::Csy, model::Stiffness::hard);
  const LinearCriticalSpeed c = linear_critical_speed(p, {100.0, 800.0, 0.5});
  ASSERT_TRUE(c.found);
  std::printf("Csy=hard: linear critical speed %.1f km/h, %.2f Hz, %s\n", c.speed_kmh, c.frequency_hz,
              c.dominant_body.c_str());
  p.creep_law = model::CreepLaw::linear;
  for (const double factor : {0.95, 1.05}) {
    model::Vehicle v(p);
    model::VehicleState s;
    for (int i = 0; i < model::kWheelsets; ++i) s.pos(model::VehicleState::wheelset(i), model::Dof::y) = 1e-5;
    v.set_state(s);
    const model::TrackInput in = model::TrackInput::uniform(factor * c.speed_kmh / 3.6, 0.0, 0.0);
    const double early = lateral_envelope(v, in, 1000, 2000);  // 5-10 s
    const double late = lateral_envelope(v, in, 3000, 4000);   // continues the run: 25-30 s
    if (factor < 1.0) {
      EXPECT_LT(late, early) << "should decay at " << factor * c.speed_kmh << " km/h";
    } else {
      EXPECT_GT(late, early) << "should grow at " << factor * c.speed_kmh << " km/h";
    }
  }
}

TEST(SpeedSweep, YQRisesWithSpeedOnAnIrregularCurve) {
  const IrregularityChoiceResult irr = resolve_irregularity({"german-low", 1, 100.0});
  ASSERT_TRUE(irr.ok) << irr.error;
  SweepPlan plan;
  plan.from_kmh = 150;
  plan.to_kmh = 450;
  plan.step_kmh = 150;
  TrackCase track;  // R = 6000 m, no cant
  track.irregularity = irr.track.get();
  const auto r = run_sweep(plan_sweep(plan, model::default_high_speed_vehicle()), track, 2);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_LT(r[0].leading_outer_dq_max, r[1].leading_outer_dq_max);
  EXPECT_LT(r[1].leading_outer_dq_max, r[2].leading_outer_dq_max);
  EXPECT_LT(r[0].leading_outer_dq_rms, r[2].leading_outer_dq_rms);
}
