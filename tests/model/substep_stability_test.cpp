// Every speed band's sub-step count (Vehicle::kSubstepBands) is stable over the whole operating
// envelope: at the steady state of every case, every eigenvalue lambda of the linearised model has
// an RK4 amplification |R(lambda h)| no larger than the exact growth |exp(lambda h)| allows (within
// 1e-9), and |lambda h| stays below 2.5 (RK4's real-axis limit is 2.785), with h the sub-step of
// the band the case's speed falls in. Profile contact (the default; its Hertz layer, track supports
// and two-point contact at the centre and at the flange root) and the conical contact.
// Two parts: the listed cases below (each at its own speed), and for every band a sweep of speeds
// from the band's lowest to its highest (the next band's start, or the envelope's 650 km/h), each
// over straight track and curves at a cant deficiency of 1 and 2 m/s^2 (the latter in flange
// contact), both creep laws, both contacts and the Kpy, Kpz, Csz, Csy soft and hard variants. The
// sweep also shows that each band's count is the smallest that holds: with one sub-step fewer
// some case of the band fails the same criterion.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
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

// The eigenvalues of the linearised model at the case's state after 5 s (the vehicle stepped with
// its own band's count); empty if the run reset.
Eigen::VectorXcd steady_state_eigenvalues(const EnvelopeCase& c) {
  Vehicle v = vehicle_for(c);
  const TrackInput in = input_for(c);
  derail::test::run_for(v, in, 5.0);
  if ((v.output().status & kStatusModelReset) != 0) return {};
  const Eigen::MatrixXd J = derail::test::jacobian(v.dynamics(), TrackFrame::from(in), v.state().q);
  return Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues();
}

// True if RK4 with `substeps` sub-steps a tick holds every eigenvalue: |R(lambda h)| <=
// max(1, |exp(lambda h)|) + 1e-9 and |lambda h| < 2.5.
bool rk4_holds(const Eigen::VectorXcd& eig, int substeps) {
  const double h = Vehicle::kTick_s / substeps;
  for (int i = 0; i < eig.size(); ++i) {
    const double re = eig[i].real() * h, im = eig[i].imag() * h;
    const auto R = derail::reference::rk4_amplification(re, im);
    if (std::hypot(R.re, R.im) > std::fmax(1.0, std::exp(re)) + 1e-9) return false;
    if (std::hypot(re, im) >= 2.5) return false;
  }
  return true;
}

// The sweep's cases at one speed: straight; 150 mm cant with 1 and 2 m/s^2 cant deficiency and
// uncanted at 1 m/s^2 (radius at least 500 m: at low speed the curve is R 500 m, with cant excess),
// both laws and both contacts; the eight variants (profile) on straight track (linear law) and in
// flange contact (2 m/s^2, heuristic law).
std::vector<EnvelopeCase> sweep_cases_at(double speed_kmh) {
  const double V = kmh_to_mps(speed_kmh);
  const auto radius_for = [V](double deficiency_mps2, double cant_mm) {
    const double a = deficiency_mps2 + kGravity_mps2 * cant_mm * 1e-3 / kStandardContactSpacing_m;
    return std::fmax(500.0, V * V / a);
  };
  std::vector<EnvelopeCase> out;
  for (ContactModel contact : {ContactModel::profile, ContactModel::conical}) {
    for (CreepLaw law : {CreepLaw::linear, CreepLaw::heuristic}) {
      out.push_back({speed_kmh, 0.0, 0.0, law, "", contact});
      out.push_back({speed_kmh, radius_for(1.0, 150.0), 150.0, law, "", contact});
      out.push_back({speed_kmh, radius_for(2.0, 150.0), 150.0, law, "", contact});
      out.push_back({speed_kmh, radius_for(1.0, 0.0), 0.0, law, "", contact});
    }
  }
  for (const char* variant : {"Kpy=hard", "Kpy=soft", "Kpz=hard", "Kpz=soft", "Csz=hard", "Csz=soft", "Csy=hard", "Csy=soft"}) {
    out.push_back({speed_kmh, 0.0, 0.0, CreepLaw::linear, variant});
    out.push_back({speed_kmh, radius_for(2.0, 150.0), 150.0, CreepLaw::heuristic, variant});
  }
  return out;
}

std::string describe(const EnvelopeCase& c) {
  return std::to_string(c.speed_kmh) + " km/h R " + std::to_string(c.radius_m) + " m cant " + std::to_string(c.cant_mm) +
         " mm " + (c.law == CreepLaw::linear ? "linear" : "heuristic") + " " +
         (c.contact == ContactModel::profile ? "profile" : "conical") + " " + c.variant;
}

// The speeds a band's sweep visits (km/h): its lowest, its highest, and between (about 25 km/h
// apart below 100 km/h, where the creep modes change fastest, 50 km/h above).
std::vector<double> band_speeds_kmh(int band) {
  const double lo = mps_to_kmh(Vehicle::kSubstepBands[band].from_speed_mps);
  const bool last = band + 1 == Vehicle::kSubstepBandCount;
  // The highest speed below the next band's start (its own count holds from there).
  double hi = mps_to_kmh(last ? Vehicle::kEnvelopeMaxSpeed_mps : Vehicle::kSubstepBands[band + 1].from_speed_mps);
  while (!last && kmh_to_mps(hi) >= Vehicle::kSubstepBands[band + 1].from_speed_mps) hi = std::nextafter(hi, 0.0);
  std::vector<double> speeds{lo};
  for (double v = lo; v < hi;) {
    v += v < 100.0 ? 12.5 : 50.0;
    speeds.push_back(std::fmin(v, hi));
  }
  return speeds;
}

}  // namespace

TEST_P(SubstepStability, EigenvaluesInsideRk4StabilityRegion) {
  const EnvelopeCase c = GetParam();
  const Eigen::VectorXcd eig = steady_state_eigenvalues(c);
  ASSERT_GT(eig.size(), 0) << "the run reset";
  const double h = Vehicle::kTick_s / Vehicle::substeps_at(kmh_to_mps(c.speed_kmh));
  double worst_radius = 0.0;
  for (int i = 0; i < eig.size(); ++i) {
    const double re = eig[i].real() * h, im = eig[i].imag() * h;
    const auto R = derail::reference::rk4_amplification(re, im);
    const double amp = std::hypot(R.re, R.im);
    const double exact = std::exp(re);
    EXPECT_LE(amp, std::fmax(1.0, exact) + 1e-9) << "eigenvalue " << eig[i] << " 1/s";
    worst_radius = std::fmax(worst_radius, std::hypot(re, im));
  }
  EXPECT_LT(worst_radius, 2.5);
  RecordProperty("max_abs_lambda_h", std::to_string(worst_radius));
}

INSTANTIATE_TEST_SUITE_P(
    Envelope, SubstepStability,
    ::testing::Values(EnvelopeCase{0, 0, 0, CreepLaw::linear, ""}, EnvelopeCase{5, 0, 0, CreepLaw::linear, ""},
                      EnvelopeCase{18, 0, 0, CreepLaw::linear, ""}, EnvelopeCase{18, 0, 0, CreepLaw::heuristic, ""},
                      EnvelopeCase{50, 500, 100, CreepLaw::heuristic, ""}, EnvelopeCase{50, 0, 0, CreepLaw::linear, ""},
                      EnvelopeCase{150, 6000, 0, CreepLaw::linear, ""}, EnvelopeCase{150, 1200, 150, CreepLaw::heuristic, ""},
                      EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, ""}, EnvelopeCase{300, 3000, 150, CreepLaw::heuristic, ""},
                      EnvelopeCase{450, 6000, 150, CreepLaw::linear, ""}, EnvelopeCase{450, 6000, 150, CreepLaw::heuristic, ""},
                      EnvelopeCase{600, 0, 0, CreepLaw::linear, ""}, EnvelopeCase{650, 0, 0, CreepLaw::heuristic, ""},
                      EnvelopeCase{600, 10000, 150, CreepLaw::heuristic, ""},
                      EnvelopeCase{18, 0, 0, CreepLaw::linear, "Kpy=hard"}, EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Kpy=hard"},
                      EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Kpz=hard"}, EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Kpz=soft"},
                      EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Csz=hard"}, EnvelopeCase{300, 6000, 0, CreepLaw::heuristic, "Csy=hard"},
                      EnvelopeCase{18, 0, 0, CreepLaw::linear, "Csy=hard"}, EnvelopeCase{600, 6000, 150, CreepLaw::linear, "Kpy=soft"},
                      EnvelopeCase{0, 0, 0, CreepLaw::linear, "", ContactModel::conical},
                      EnvelopeCase{5, 0, 0, CreepLaw::linear, "", ContactModel::conical},
                      EnvelopeCase{50, 500, 100, CreepLaw::heuristic, "", ContactModel::conical},
                      EnvelopeCase{300, 3000, 150, CreepLaw::heuristic, "", ContactModel::conical},
                      EnvelopeCase{650, 0, 0, CreepLaw::heuristic, "", ContactModel::conical},
                      EnvelopeCase{150, 700, 100, CreepLaw::heuristic, ""},
                      EnvelopeCase{250, 1500, 150, CreepLaw::heuristic, ""}));

class SubstepBandSweep : public ::testing::TestWithParam<int> {};

// Every case of the band's sweep holds with the band's count, and with one fewer at least one
// fails: the count is proven, and the proof would catch it lowered.
TEST_P(SubstepBandSweep, BandCountHoldsOverTheEnvelopeAndOneFewerFails) {
  const int band = GetParam();
  const int substeps = Vehicle::kSubstepBands[band].substeps;
  int cases = 0, failing_with_one_fewer = 0;
  for (double speed_kmh : band_speeds_kmh(band)) {
    ASSERT_EQ(Vehicle::substeps_at(kmh_to_mps(speed_kmh)), substeps) << speed_kmh << " km/h is in the band";
    for (const EnvelopeCase& c : sweep_cases_at(speed_kmh)) {
      const Eigen::VectorXcd eig = steady_state_eigenvalues(c);
      ASSERT_GT(eig.size(), 0) << describe(c) << ": the run reset";
      EXPECT_TRUE(rk4_holds(eig, substeps)) << describe(c) << " with " << substeps << " sub-steps";
      if (!rk4_holds(eig, substeps - 1)) ++failing_with_one_fewer;
      ++cases;
    }
  }
  EXPECT_GT(failing_with_one_fewer, 0) << "no case needs " << substeps << " sub-steps: the band's count is not the smallest";
  RecordProperty("cases", std::to_string(cases));
  RecordProperty("cases_failing_with_one_fewer", std::to_string(failing_with_one_fewer));
}

INSTANTIATE_TEST_SUITE_P(Bands, SubstepBandSweep, ::testing::Range(0, Vehicle::kSubstepBandCount));
