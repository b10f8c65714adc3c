#pragma once
// The vehicle as the rest of derail sees it: one call per 5 ms tick, fixed work, no heap.
#include <cstdint>

#include "derail/model/physical_constants.hpp"
#include "derail/model/rk4.hpp"
#include "derail/model/tick_output.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle_dynamics.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/model/vehicle_state.hpp"

namespace derail::model {

class Vehicle {
 public:
  // The tick, defined once for the whole product: the model, the monitor and every port.
  static constexpr int kTickRate_Hz = 200;
  static constexpr double kTick_s = 1.0 / kTickRate_Hz;  // 0.005 s, the same double as the literal
  static constexpr std::int64_t kTick_ns = 1'000'000'000 / kTickRate_Hz;
  // RK4 sub-steps per tick, chosen from the speed by a fixed table of bands (a comparison of the
  // input speed with constants: the same count for the same input on every target). Each band's
  // count is proven stable over the envelope from the eigenvalues of the linearised model, and
  // one fewer fails there (tests/model/substep_stability_test.cpp). Below 40 km/h the wheelset
  // creep modes are the stiffest (the creep damping grows like f/(m max(V, V_ref))): 8 below 25
  // km/h (7 fails at 5-15 km/h), 6 from 25 km/h (it holds from 22; 5 fails at 25, 4 at 30). From
  // 40 km/h up: 4, set by the flange-contact modes, which are sporadic in the speed (the flange
  // row a wheel settles on) and reach |lambda| 1.76e3 1/s (585 km/h): 3 fails there, and 2 fails
  // in flange states from 40 to 590 km/h (|lambda h| up to 4.4). Every count is even, so that the
  // mid-tick force sample falls on a sub-step end.
  struct SubstepBand {
    double from_speed_mps;  // the band holds from here (inclusive) to the next band's start
    int substeps;
  };
  static constexpr int kSubstepBandCount = 3;
  static constexpr SubstepBand kSubstepBands[kSubstepBandCount] = {
      {0.0, 8}, {kmh_to_mps(25.0), 6}, {kmh_to_mps(40.0), 4}};
  static constexpr int kMaxSubsteps = 8;  // the lowest band's: the worst-case tick
  // The sub-step count of a tick at this speed (a valid, non-negative speed).
  static constexpr int substeps_at(double speed_mps) {
    int n = kSubstepBands[0].substeps;
    for (int b = 1; b < kSubstepBandCount; ++b) {
      if (speed_mps >= kSubstepBands[b].from_speed_mps) n = kSubstepBands[b].substeps;
    }
    return n;
  }
  static constexpr double kEnvelopeMaxSpeed_mps = kmh_to_mps(650.0);  // proven up to here; above it: flagged

  // `contact_table`: the table of a profile-contact vehicle that a host loaded (it must outlive the
  // vehicle); null: the built-in one of params.contact_table_hash (VehicleDynamics).
  explicit Vehicle(const VehicleParams& params, const ContactGeometry* contact_table = nullptr);

  // One tick: validates the input, integrates 5 ms, checks the state, computes the outputs (and
  // the force samples inside the tick, TickOutput::sample).
  const TickOutput& step(const TrackInput& input);

  // The outputs of the current state under this input, without stepping: what a run at the
  // input's speed and geometry shows at its start (time 0). Every sample is that instant. An
  // invalid input leaves the outputs as they are, flagged kStatusInvalidInput, as step() does.
  const TickOutput& evaluate(const TrackInput& input);

  // Back to static equilibrium on straight, level track (the state every run starts from).
  void reset();

  const VehicleState& state() const { return state_; }
  void set_state(const VehicleState& s) { state_ = s; }
  const TickOutput& output() const { return output_; }
  const VehicleDynamics& dynamics() const { return dynamics_; }
  double time_s() const { return static_cast<double>(ticks_) * kTick_s; }
  long long ticks() const { return ticks_; }
  long long resets() const { return resets_; }

  // True if every state is finite and inside the bounds a physical (still railed) vehicle keeps.
  static bool state_is_sane(const StateVector& q);

 private:
  void evaluate_outputs(const TickTerms& terms, double tau_s, StatusFlags extra);
  // The forces at sub-step time tau_s of the tick into output_.sample[index]; xdot receives the
  // state derivative there.
  void sample_forces(const TickTerms& terms, double tau_s, int index, StateVector& xdot);
  // Every sample the end-of-tick values (after a reset, or for evaluate()).
  void samples_from_outputs(double at_s);

  VehicleDynamics dynamics_;
  VehicleState state_;
  TickOutput output_;
  Rk4Workspace<kStates> work_;
  StateVector scratch_;
  TickOutput sample_scratch_;
  long long ticks_ = 0;
  long long resets_ = 0;
};

namespace detail {
constexpr bool substep_bands_are_well_formed() {
  if (Vehicle::kSubstepBands[0].from_speed_mps != 0.0 || Vehicle::kSubstepBands[0].substeps != Vehicle::kMaxSubsteps)
    return false;
  for (int b = 0; b < Vehicle::kSubstepBandCount; ++b) {
    const Vehicle::SubstepBand& band = Vehicle::kSubstepBands[b];
    if (band.substeps < 2 || band.substeps % 2 != 0 || band.substeps > Vehicle::kMaxSubsteps) return false;
    if (b > 0 && band.from_speed_mps <= Vehicle::kSubstepBands[b - 1].from_speed_mps) return false;
  }
  return true;
}
}  // namespace detail
static_assert(detail::substep_bands_are_well_formed(),
              "bands ascend from 0 with the most sub-steps; every count even (the mid-tick sample), at least 2");

}  // namespace derail::model
