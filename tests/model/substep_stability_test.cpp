// Every speed band's sub-step count (Vehicle::kSubstepBands) is stable over the whole operating
// envelope: at the steady state of every case, every eigenvalue lambda of the linearised model is
// held by RK4 with the sub-step h of the band the case's speed falls in. A decaying or neutral
// mode (Re lambda <= 0) must not grow: |R(lambda h)| <= 1 (within 1e-9). A growing mode (Re lambda
// > 0: the linear law's hunting above its critical speed, some flange states) must not grow faster
// than it does: ln |R(lambda h)| <= (1 + 1e-3) Re(lambda h), its growth rate at most 0.1 % high.
// (Not |R| <= |exp(lambda h)| within 1e-9, as this test asked before: RK4's error there is of
// order (lambda h)^5 with a phase of its own, so some growing mode exceeds any absolute bound for
// every sub-step count; the dense sweep found one at 580 km/h, 2e-6 above, 1e-5 in rate, with 4.)
// And |lambda h| stays below 2.5 (RK4's real-axis limit is 2.785). Profile contact (the default;
// its Hertz layer, track supports and two-point contact at the centre and at the flange root) and
// the conical contact.
// Two parts: the listed cases below (each at its own speed), and for every band a sweep of speeds
// 5 km/h apart from the band's lowest to its highest (the next band's start, or the envelope's 650
// km/h), each over straight track and curves at a cant deficiency of 1 and 2 m/s^2 (the latter in
// flange contact) down to R 250 m, both creep laws, both contacts and the Kpy, Kpz, Csz, Csy soft
// and hard variants. The flange states are sporadic in the speed (the two-point and steep-flank
// rows the wheel settles on): their stiffest mode reaches |lambda| 1.76e3 1/s at 585 km/h and
// 1.49e3 at 280 km/h, but 1.2e3 or less 5 km/h either side, so a coarser sweep misses them. The
// sweep also shows that each band's count is the smallest that holds: with one sub-step fewer
// some case of the band fails the same criterion. A case whose run reset at any time has no
// steady state and fails (the model restarts centred: checking only the last tick's status, as
// this test did before, let 128 cases of the Kpz soft variant in curves pass on the state after
// their reset).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "reference/closed_form.hpp"
#include "support/model_runs.hpp"

using namespace derail::model;

struct EnvelopeCase {
  double speed_kmh;
  double radius_m;  // 0: straight
  double cant_mm;
  CreepLaw law;
  const char* variant;  // "" or e.g. "Kpy=hard"
  ContactModel contact = ContactModel::profile;
};

class SubstepStability : public ::testing::TestWithParam<EnvelopeCase> {};

namespace {

Vehicle vehicle_for(const EnvelopeCase& c) {
  VehicleParams p = default_high_speed_vehicle();
  p.creep_law = c.law;
  p.contact_model = c.contact;
  const std::string variant = c.variant;
  if (!variant.empty()) {
    apply_variant(p, *parse_varied_parameter(variant.substr(0, 3)), *parse_stiffness(variant.substr(4)));
  }
  return Vehicle(p);
}

TrackInput input_for(const EnvelopeCase& c) {
  const double kappa = c.radius_m == 0.0 ? 0.0 : 1.0 / c.radius_m;
  return TrackInput::uniform(kmh_to_mps(c.speed_kmh), kappa, cant_angle_rad(c.cant_mm * 1e-3, kappa));
}

// Curves sharper than this are entered through a transition, not as a step: a step into them is
// no track, and its jolt makes the model reset before the curve's state is reached.
constexpr double kStepEntryMinRadius_m = 500.0;
constexpr double kSharpCurveMinRadius_m = 250.0;  // the envelope's sharpest curve
constexpr double kTransition_s = 3.0;

// Up to the case's curve in kTransition_s: curvature and cant rise linearly (their rates given), on
// every wheelset at once. False if the model reset.
bool enter_through_transition(Vehicle& v, const TrackInput& curve) {
  const int ticks = static_cast<int>(kTransition_s / Vehicle::kTick_s + 0.5);
  const TrackPoint& end = curve.at[0];
  for (int k = 0; k < ticks; ++k) {
    const double share = (k + 0.5) / ticks;
    TrackInput in = TrackInput::uniform(curve.speed_mps, end.curvature_per_m * share, end.cant_rad * share);
    for (TrackPoint& p : in.at) {
      p.curvature_rate_per_m_s = end.curvature_per_m / kTransition_s;
      p.cant_rate_radps = end.cant_rad / kTransition_s;
    }
    v.step(in);
  }
  return v.resets() == 0;
}

// The eigenvalues of the linearised model at the case's state 5 s after it starts (the vehicle
// stepped with its own band's count: a step into the curve, or for a curve sharper than R 500 m a
// 3 s transition and 2 s in the curve); empty if the run reset at any time.
Eigen::VectorXcd steady_state_eigenvalues(const EnvelopeCase& c) {
  Vehicle v = vehicle_for(c);
  const TrackInput in = input_for(c);
  double in_curve_s = 5.0;
  if (c.radius_m > 0.0 && c.radius_m < kStepEntryMinRadius_m) {
    if (!enter_through_transition(v, in)) return {};
    in_curve_s -= kTransition_s;
  }
  derail::test::run_for(v, in, in_curve_s);
  if (v.resets() != 0) return {};
  const Eigen::MatrixXd J = derail::test::jacobian(v.dynamics(), TrackFrame::from(in), v.state().q);
  return Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues();
}

// Whether RK4 holds the eigenvalue lambda at the sub-step h, by the criteria above (z = lambda h).
bool rk4_holds(std::complex<double> z) {
  const auto R = derail::reference::rk4_amplification(z.real(), z.imag());
  const double amp = std::hypot(R.re, R.im);
  if (std::abs(z) >= 2.5) return false;
  if (!(amp > 1.0 + 1e-9)) return true;
  return z.real() > 0.0 && std::log(amp) <= (1.0 + 1e-3) * z.real();
}

// True if RK4 with `substeps` sub-steps a tick holds every eigenvalue.
bool rk4_holds(const Eigen::VectorXcd& eig, int substeps) {
  const double h = Vehicle::kTick_s / substeps;
  for (int i = 0; i < eig.size(); ++i) {
    if (!rk4_holds(eig[i] * h)) return false;
  }
  return true;
}

// The variants of the sweep. Kpz soft is statically unstable in roll (its primary springs' roll
// stiffness about equals the weight above them times its height, docs/report): it falls over in
// a curve (KpzSoftVariant below), so it has no curved steady state to prove and runs straight only.
constexpr const char* kVariants[] = {"Kpy=hard", "Kpy=soft", "Kpz=hard", "Kpz=soft",
                                     "Csz=hard", "Csz=soft", "Csy=hard", "Csy=soft"};
bool falls_over_in_curves(const char* variant) { return std::string(variant) == "Kpz=soft"; }

// The sweep's cases at one speed: straight; 150 mm cant with 1 and 2 m/s^2 cant deficiency and
// uncanted at 1 m/s^2 (radius at least 500 m: at low speed the curve is R 500 m, with cant excess),
// both laws and both contacts; the variants (profile) on straight track (linear law) and in flange
// contact (2 m/s^2, heuristic law). Where those curves are R 500 m, the sharp curves too: 150 mm
// cant at 1 and 2 m/s^2 with R 250 m at least (entered through a transition), both laws and both
// contacts, and the variants at 2 m/s^2 (heuristic law).
std::vector<EnvelopeCase> sweep_cases_at(double speed_kmh) {
  const double V = kmh_to_mps(speed_kmh);
  const auto radius_for = [V](double deficiency_mps2, double cant_mm, double min_radius_m) {
    const double a = deficiency_mps2 + kGravity_mps2 * cant_mm * 1e-3 / kStandardContactSpacing_m;
    return std::fmax(min_radius_m, V * V / a);
  };
  std::vector<EnvelopeCase> out;
  for (ContactModel contact : {ContactModel::profile, ContactModel::conical}) {
    for (CreepLaw law : {CreepLaw::linear, CreepLaw::heuristic}) {
      out.push_back({speed_kmh, 0.0, 0.0, law, "", contact});
      out.push_back({speed_kmh, radius_for(1.0, 150.0, 500.0), 150.0, law, "", contact});
      out.push_back({speed_kmh, radius_for(2.0, 150.0, 500.0), 150.0, law, "", contact});
      out.push_back({speed_kmh, radius_for(1.0, 0.0, 500.0), 0.0, law, "", contact});
    }
  }
  for (const char* variant : kVariants) {
    out.push_back({speed_kmh, 0.0, 0.0, CreepLaw::linear, variant});
    if (!falls_over_in_curves(variant)) {
      out.push_back({speed_kmh, radius_for(2.0, 150.0, 500.0), 150.0, CreepLaw::heuristic, variant});
    }
  }
  if (radius_for(2.0, 150.0, kSharpCurveMinRadius_m) < kStepEntryMinRadius_m) {
    for (ContactModel contact : {ContactModel::profile, ContactModel::conical}) {
      for (CreepLaw law : {CreepLaw::linear, CreepLaw::heuristic}) {
        for (double deficiency_mps2 : {1.0, 2.0}) {
          const double r = radius_for(deficiency_mps2, 150.0, kSharpCurveMinRadius_m);
          if (r < kStepEntryMinRadius_m) out.push_back({speed_kmh, r, 150.0, law, "", contact});
        }
      }
    }
    for (const char* variant : kVariants) {
      if (falls_over_in_curves(variant)) continue;
      out.push_back({speed_kmh, radius_for(2.0, 150.0, kSharpCurveMinRadius_m), 150.0, CreepLaw::heuristic, variant});
    }
  }
  return out;
}

std::string describe(const EnvelopeCase& c) {
  return std::to_string(c.speed_kmh) + " km/h R " + std::to_string(c.radius_m) + " m cant " +
         std::to_string(c.cant_mm) + " mm " + (c.law == CreepLaw::linear ? "linear" : "heuristic") + " " +
         (c.contact == ContactModel::profile ? "profile" : "conical") + " " + c.variant;
}

// The speeds a band's sweep visits (km/h): its lowest, every 5 km/h above, and its highest.
std::vector<double> band_speeds_kmh(int band) {
  const double lo = mps_to_kmh(Vehicle::kSubstepBands[band].from_speed_mps);
  const bool last = band + 1 == Vehicle::kSubstepBandCount;
  // The highest speed below the next band's start (its own count holds from there).
  double hi = mps_to_kmh(last ? Vehicle::kEnvelopeMaxSpeed_mps : Vehicle::kSubstepBands[band + 1].from_speed_mps);
  while (!last && kmh_to_mps(hi) >= Vehicle::kSubstepBands[band + 1].from_speed_mps) hi = std::nextafter(hi, 0.0);
  std::vector<double> speeds{lo};
  for (double v = lo; v < hi;) {
    v += 5.0;
    speeds.push_back(std::fmin(v, hi));
  }
  return speeds;
}

// The sweep runs in this many parts a band (every part-th speed), so that ctest spreads it.
constexpr int kSweepParts = 8;

}  // namespace

TEST_P(SubstepStability, EigenvaluesInsideRk4StabilityRegion) {
  const EnvelopeCase c = GetParam();
  const Eigen::VectorXcd eig = steady_state_eigenvalues(c);
  ASSERT_GT(eig.size(), 0) << "the run reset";
  const double h = Vehicle::kTick_s / Vehicle::substeps_at(kmh_to_mps(c.speed_kmh));
  double worst_radius = 0.0;
  for (int i = 0; i < eig.size(); ++i) {
    EXPECT_TRUE(rk4_holds(eig[i] * h)) << "eigenvalue " << eig[i] << " 1/s";
    worst_radius = std::fmax(worst_radius, std::abs(eig[i] * h));
  }
  RecordProperty("max_abs_lambda_h", std::to_string(worst_radius));
}

INSTANTIATE_TEST_SUITE_P(
    Envelope, SubstepStability,
    ::testing::Values(
        EnvelopeCase{0, 0, 0, CreepLaw::linear, ""}, EnvelopeCase{5, 0, 0, CreepLaw::linear, ""},
        EnvelopeCase{18, 0, 0, CreepLaw::linear, ""}, EnvelopeCase{18, 0, 0, CreepLaw::heuristic, ""},
        EnvelopeCase{50, 500, 100, CreepLaw::heuristic, ""}, EnvelopeCase{50, 0, 0, CreepLaw::linear, ""},
        EnvelopeCase{150, 6000, 0, CreepLaw::linear, ""}, EnvelopeCase{150, 1200, 150, CreepLaw::heuristic, ""},
        EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, ""}, EnvelopeCase{300, 3000, 150, CreepLaw::heuristic, ""},
        EnvelopeCase{450, 6000, 150, CreepLaw::linear, ""}, EnvelopeCase{450, 6000, 150, CreepLaw::heuristic, ""},
        EnvelopeCase{600, 0, 0, CreepLaw::linear, ""}, EnvelopeCase{650, 0, 0, CreepLaw::heuristic, ""},
        EnvelopeCase{600, 10000, 150, CreepLaw::heuristic, ""}, EnvelopeCase{18, 0, 0, CreepLaw::linear, "Kpy=hard"},
        EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Kpy=hard"},
        EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Kpz=hard"},
        EnvelopeCase{300, 6000, 150, CreepLaw::heuristic, "Kpz=soft"},
        EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Csz=hard"},
        EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Csy=hard"},
        EnvelopeCase{18, 0, 0, CreepLaw::linear, "Csy=hard"},
        EnvelopeCase{600, 10000, 150, CreepLaw::linear, "Kpy=soft"},
        EnvelopeCase{0, 0, 0, CreepLaw::linear, "", ContactModel::conical},
        EnvelopeCase{5, 0, 0, CreepLaw::linear, "", ContactModel::conical},
        EnvelopeCase{50, 500, 100, CreepLaw::heuristic, "", ContactModel::conical},
        EnvelopeCase{300, 3000, 150, CreepLaw::heuristic, "", ContactModel::conical},
        EnvelopeCase{650, 0, 0, CreepLaw::heuristic, "", ContactModel::conical},
        EnvelopeCase{150, 700, 100, CreepLaw::heuristic, ""}, EnvelopeCase{250, 1500, 150, CreepLaw::heuristic, ""}));

// The criteria themselves, at values of R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 worked out apart
// (complex arithmetic in another language): decaying modes inside the region (|R(-1)| = 0.375,
// |R(-2.4)| = 0.558) and one beyond the 2.5 margin (|R(-2.6)| = 0.755); a neutral mode RK4 damps
// (|R(2i)| = 0.745); growing modes RK4 grows as fast (|R(0.3 + 0.5i)| = 1.349844 against
// exp(0.3) = 1.349859) or slower (R(1) = 2.708333 against e), and one it grows 0.25 % too fast
// (|R(0.5 + 0.8i)| = 1.650790, exp(0.5) = 1.648721: a rate of 1.0025 times the mode's).
TEST(Rk4Criterion, HoldsAndFailsWhereTheStabilityRegionSays) {
  EXPECT_TRUE(rk4_holds({-1.0, 0.0}));
  EXPECT_TRUE(rk4_holds({-2.4, 0.0}));
  EXPECT_FALSE(rk4_holds({-2.6, 0.0}));
  EXPECT_TRUE(rk4_holds({0.0, 2.0}));
  EXPECT_TRUE(rk4_holds({0.3, 0.5}));
  EXPECT_TRUE(rk4_holds({1.0, 0.0}));
  EXPECT_FALSE(rk4_holds({0.5, 0.8}));
}

// Why the sweep leaves Kpz soft out of curves: in R 500 m with 150 mm cant at 40 km/h (cant
// excess) and in R 6000 m uncanted at 300 km/h (1.2 m/s^2 deficiency) it falls over and the model
// resets, where the nominal vehicle and Kpz hard run on; on straight track it runs on as well. If
// it stopped falling over, its curves would belong in the sweep again.
TEST(KpzSoftVariant, FallsOverInCurvesWhereTheOthersRunOn) {
  const EnvelopeCase inward{40, 500, 150, CreepLaw::heuristic, "Kpz=soft"};
  const EnvelopeCase outward{300, 6000, 0, CreepLaw::heuristic, "Kpz=soft"};
  for (const EnvelopeCase& c : {inward, outward}) {
    for (const char* variant : {"Kpz=soft", "", "Kpz=hard"}) {
      EnvelopeCase k = c;
      k.variant = variant;
      Vehicle v = vehicle_for(k);
      derail::test::run_for(v, input_for(k), 5.0);
      if (falls_over_in_curves(variant)) {
        EXPECT_GT(v.resets(), 0) << describe(k);
      } else {
        EXPECT_EQ(v.resets(), 0) << describe(k);
      }
    }
  }
  Vehicle straight = vehicle_for({40, 0, 0, CreepLaw::heuristic, "Kpz=soft"});
  derail::test::run_for(straight, input_for({40, 0, 0, CreepLaw::heuristic, "Kpz=soft"}), 5.0);
  EXPECT_EQ(straight.resets(), 0);
}

struct SweepPart {
  int band;
  int part;  // the band's speeds i with i % kSweepParts == part
};

class SubstepBandSweep : public ::testing::TestWithParam<SweepPart> {};

// Every case of the part's speeds holds with the band's count.
TEST_P(SubstepBandSweep, BandCountHoldsOverTheEnvelope) {
  const SweepPart p = GetParam();
  const int substeps = Vehicle::kSubstepBands[p.band].substeps;
  const std::vector<double> speeds = band_speeds_kmh(p.band);
  int cases = 0;
  double worst_radius = 0.0;
  for (std::size_t i = static_cast<std::size_t>(p.part); i < speeds.size(); i += kSweepParts) {
    ASSERT_EQ(Vehicle::substeps_at(kmh_to_mps(speeds[i])), substeps) << speeds[i] << " km/h is in the band";
    for (const EnvelopeCase& c : sweep_cases_at(speeds[i])) {
      const Eigen::VectorXcd eig = steady_state_eigenvalues(c);
      ASSERT_GT(eig.size(), 0) << describe(c) << ": the run reset";
      EXPECT_TRUE(rk4_holds(eig, substeps)) << describe(c) << " with " << substeps << " sub-steps";
      for (int k = 0; k < eig.size(); ++k)
        worst_radius = std::fmax(worst_radius, std::abs(eig[k]) * Vehicle::kTick_s / substeps);
      ++cases;
    }
  }
  EXPECT_GT(cases, 0) << "an empty part proves nothing";
  RecordProperty("cases", std::to_string(cases));
  RecordProperty("max_abs_lambda_h", std::to_string(worst_radius));
}

// The parts that hold speeds (a band of fewer speeds than kSweepParts has fewer parts).
std::vector<SweepPart> all_sweep_parts() {
  std::vector<SweepPart> out;
  for (int b = 0; b < Vehicle::kSubstepBandCount; ++b) {
    const int speeds = static_cast<int>(band_speeds_kmh(b).size());
    for (int k = 0; k < kSweepParts && k < speeds; ++k) out.push_back({b, k});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Bands, SubstepBandSweep, ::testing::ValuesIn(all_sweep_parts()),
                         [](const ::testing::TestParamInfo<SweepPart>& part) {
                           return "band" + std::to_string(part.param.band) + "_part" + std::to_string(part.param.part);
                         });

class SubstepBandOneFewer : public ::testing::TestWithParam<int> {};

// With one sub-step fewer some case of the band's sweep fails: the count is the smallest that
// holds, and the proof would catch it lowered. The speeds are searched from the band's highest
// down (the upper band's witness is a flange state near its top), to the first failing case.
TEST_P(SubstepBandOneFewer, SomeCaseOfTheBandFailsWithOneFewer) {
  const int band = GetParam();
  const int fewer = Vehicle::kSubstepBands[band].substeps - 1;
  std::vector<double> speeds = band_speeds_kmh(band);
  for (auto it = speeds.rbegin(); it != speeds.rend(); ++it) {
    for (const EnvelopeCase& c : sweep_cases_at(*it)) {
      const Eigen::VectorXcd eig = steady_state_eigenvalues(c);
      ASSERT_GT(eig.size(), 0) << describe(c) << ": the run reset";
      if (!rk4_holds(eig, fewer)) {
        RecordProperty("witness", describe(c));
        return;
      }
    }
  }
  ADD_FAILURE() << "no case of band " << band << " needs " << fewer + 1 << " sub-steps: the count is not the smallest";
}

INSTANTIATE_TEST_SUITE_P(Bands, SubstepBandOneFewer, ::testing::Range(0, Vehicle::kSubstepBandCount));
