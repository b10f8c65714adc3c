#include "derail/model/vehicle.hpp"

#include <cmath>

namespace derail::model {
namespace {

bool input_is_valid(const TrackInput& in) {
  if (!std::isfinite(in.speed_mps) || in.speed_mps < 0.0) return false;
  for (const TrackPoint& p : in.at) {
    if (!std::isfinite(p.curvature_per_m) || !std::isfinite(p.cant_rad) || !std::isfinite(p.curvature_rate_per_m_s) ||
        !std::isfinite(p.cant_rate_radps))
      return false;
    if (std::fabs(p.cant_rad) > 0.5) return false;
    for (int s = 0; s < kSides; ++s) {
      const unsigned u = static_cast<unsigned>(s);
      if (!std::isfinite(p.rail_lateral_m[u]) || !std::isfinite(p.rail_vertical_m[u]) ||
          !std::isfinite(p.rail_lateral_rate_mps[u]) || !std::isfinite(p.rail_vertical_rate_mps[u]))
        return false;
    }
  }
  return true;
}

}  // namespace

Vehicle::Vehicle(const VehicleParams& params, const ContactGeometry* contact_table) : dynamics_(params, contact_table) {
  scratch_.setZero();
  reset();
  if (dynamics_.contact_ready()) {
    const TrackFrame frame = TrackFrame::from(TrackInput{});
    evaluate_outputs(dynamics_.tick_terms(frame), 0.0, kStatusOk);
    samples_from_outputs(0.0);
  } else {
    output_.status = kStatusNoContactTable;
  }
}

void Vehicle::reset() { state_.q.setZero(); }

bool Vehicle::state_is_sane(const StateVector& q) {
  // Bounds (m, rad): past them the vehicle has left the rails or the model its validity.
  constexpr double kMaxBodyTranslation_m = 0.3;
  constexpr double kMaxWheelsetLateral_m = 0.06;
  constexpr double kMaxWheelsetVertical_m = 0.05;
  constexpr double kMaxAngle_rad = 0.2;
  for (int i = 0; i < kStates; ++i) {
    if (!std::isfinite(q[i])) return false;
  }
  for (int b = 0; b < kBodies; ++b) {
    const bool wheelset = !has_pitch(b);
    const int o = body_offset(b);
    if (std::fabs(q[o]) > (wheelset ? kMaxWheelsetLateral_m : kMaxBodyTranslation_m)) return false;
    if (std::fabs(q[o + 1]) > (wheelset ? kMaxWheelsetVertical_m : kMaxBodyTranslation_m)) return false;
    for (int d = 2; d < body_dof_count(b); ++d) {
      if (std::fabs(q[o + d]) > kMaxAngle_rad) return false;
    }
  }
  return true;
}

const TickOutput& Vehicle::step(const TrackInput& input) {
  if (!dynamics_.contact_ready()) {
    // Profile contact without its table: nothing to step with (the host names the missing table).
    output_.status = static_cast<StatusFlags>(output_.status | kStatusNoContactTable);
    ++ticks_;
    return output_;
  }
  if (!input_is_valid(input)) {
    // Not stepped: the last outputs stand, flagged, so nothing non-finite can leave the model.
    output_.status = static_cast<StatusFlags>(output_.status | kStatusInvalidInput);
    ++ticks_;
    return output_;
  }
  const TrackFrame frame = TrackFrame::from(input);
  const TickTerms terms = dynamics_.tick_terms(frame);  // once a tick, not in every derivative
  auto f = [&](double tau, const StateVector& x, StateVector& xdot) { dynamics_.derivative(terms, tau, x, xdot); };
  static_assert(TickOutput::kSamplesPerTick == 2, "one mid-tick sample and the tick's end");
  const int substeps = substeps_at(input.speed_mps);
  const double h = kTick_s / substeps;  // 8: the same double as kTick_s / 8 everywhere
  const int mid = substeps / 2;
  for (int k = 0; k < substeps; ++k) {
    if (k == mid) {
      // The mid-tick sample's derivative is this sub-step's first stage (same time, same state).
      rk4_step_given_k1<kStates>(f, k * h, h, state_.q, work_);
    } else {
      rk4_step<kStates>(f, k * h, h, state_.q, work_);
    }
    if (k + 1 == mid) sample_forces(terms, mid * h, 0, work_.k1);
  }
  StatusFlags extra = kStatusOk;
  const bool sane = state_is_sane(state_.q);
  if (!sane) {
    reset();
    ++resets_;
    extra = static_cast<StatusFlags>(extra | kStatusModelReset);
  }
  if (input.speed_mps > kEnvelopeMaxSpeed_mps) extra = static_cast<StatusFlags>(extra | kStatusOutsideEnvelope);
  ++ticks_;
  evaluate_outputs(terms, kTick_s, extra);
  auto& last = output_.sample[TickOutput::kSamplesPerTick - 1];
  last.at_s = kTick_s;
  last.wheel = output_.wheel;
  last.sum_y_N = output_.sum_y_N;
  // After a reset the samples inside the tick belong to a state that has left the rails: the
  // tick reports the reset state throughout.
  if (!sane) samples_from_outputs(kTick_s);
  return output_;
}

const TickOutput& Vehicle::evaluate(const TrackInput& input) {
  if (!input_is_valid(input)) {
    output_.status = static_cast<StatusFlags>(output_.status | kStatusInvalidInput);
    return output_;
  }
  const StatusFlags extra = input.speed_mps > kEnvelopeMaxSpeed_mps ? kStatusOutsideEnvelope : kStatusOk;
  const TrackFrame frame = TrackFrame::from(input);
  evaluate_outputs(dynamics_.tick_terms(frame), 0.0, extra);
  samples_from_outputs(0.0);
  return output_;
}

void Vehicle::sample_forces(const TickTerms& terms, double tau_s, int index, StateVector& xdot) {
  dynamics_.derivative(terms, tau_s, state_.q, xdot, &sample_scratch_);
  const double q_static = dynamics_.static_wheel_load_N();
  ForceSample& s = output_.sample[static_cast<unsigned>(index)];
  s.at_s = tau_s;
  s.sum_y_N = sample_scratch_.sum_y_N;
  for (unsigned i = 0; i < static_cast<unsigned>(kWheels); ++i) {
    WheelOutput w = sample_scratch_.wheel[i];
    w.unloading = (q_static - w.Q_N) / q_static;
    w.dq = w.lifted ? 0.0 : w.Y_N / w.Q_N;
    s.wheel[i] = w;
  }
}

void Vehicle::samples_from_outputs(double at_s) {
  for (ForceSample& s : output_.sample) {
    s.at_s = at_s;
    s.wheel = output_.wheel;
    s.sum_y_N = output_.sum_y_N;
  }
}

void Vehicle::evaluate_outputs(const TickTerms& terms, double tau_s, StatusFlags extra) {
  output_.status = kStatusOk;  // the derivative adds what only the contact knows
  dynamics_.derivative(terms, tau_s, state_.q, scratch_, &output_);
  const double q_static = dynamics_.static_wheel_load_N();
  StatusFlags status = static_cast<StatusFlags>(extra | output_.status);
  output_.flanging_wheel = -1;
  output_.flanging_contact_angle_rad = 0.0;
  output_.dq_max = 0.0;
  output_.dq_max_wheel = -1;
  output_.unloading_max = 0.0;
  output_.unloading_max_wheel = -1;
  for (int i = 0; i < kWheels; ++i) {
    WheelOutput& w = output_.wheel[static_cast<unsigned>(i)];
    w.unloading = (q_static - w.Q_N) / q_static;
    w.dq = w.lifted ? 0.0 : w.Y_N / w.Q_N;
    if (w.lifted) status = static_cast<StatusFlags>(status | kStatusWheelLift);
    if (w.flange_contact) status = static_cast<StatusFlags>(status | kStatusFlangeContact);
    if (!w.lifted && (output_.dq_max_wheel < 0 || w.dq > output_.dq_max)) {
      output_.dq_max = w.dq;
      output_.dq_max_wheel = i;
    }
    if (output_.unloading_max_wheel < 0 || w.unloading > output_.unloading_max) {
      output_.unloading_max = w.unloading;
      output_.unloading_max_wheel = i;
    }
    if (!w.lifted && (output_.flanging_wheel < 0 || w.contact_angle_rad > output_.flanging_contact_angle_rad)) {
      output_.flanging_wheel = i;
      output_.flanging_contact_angle_rad = w.contact_angle_rad;
    }
  }
  output_.status = status;
}

}  // namespace derail::model
