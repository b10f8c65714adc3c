#pragma once
// Alert levels from the processed Y/Q, wheel unloading, lift, stale inputs and the prediction
// ahead, with hysteresis. Allocation-free and exception-free: one update() per 200 Hz tick.
//
// Conditions, per level (a level holds if any of its conditions holds):
//   critical: Y/Q >= critical limit (1.2, or min(1.2, Nadal) if flange angle and friction are set)
//             [dq_now]; any wheel lifted [wheel_lift]
//   warning:  the model reset within the last second, or latched (the monitor's model fault,
//             monitor.hpp) [model_fault]; Y/Q >= warning_dq [dq_now]; unloading dQ/Q0 >=
//             unloading_warning (Q below 10 % of static, FRA) [wheel_unloading]
//   caution:  Y/Q >= caution_dq [dq_now]; unloading >= unloading_caution [wheel_unloading];
//             predicted Y/Q >= caution_dq or predicted unloading >= unloading_caution ahead
//             [dq_predicted_ahead]; inputs lost, or any non-finite input value [inputs_lost]
//   at the level configured for them: every criterion that drives the alert (criteria.hpp,
//             CriteriaConfig::drivers) and is exceeded, value / limit >= 1 [its reason: dq_now
//             for the Y/Q and L/V criteria, track_shift_force, wheel_unloading]; quiet below
//             1 - clear_margin
// Unloading and lift are different reasons: a wheel unloaded to 0.9 still carries 10 % of its
// static load; a lift (Q <= 0) is critical whatever the thresholds. The reason is that of the
// highest level that holds; ties in the order model_fault, dq_now, wheel_lift, wheel_unloading,
// dq_predicted_ahead, inputs_lost (a model fault first: after a reset the Y/Q is that of the
// reset state, not of the vehicle).
//
// Hysteresis: a level rises at once. A level L is "quiet" on a tick when every condition of L and
// of the levels above is below its threshold minus clear_margin (same margin in dQ/Q0 units for
// unloading and in value / limit for a criterion; boolean conditions simply false; a non-finite
// value is never quiet). The level drops
// from L only once L has been quiet for hold_s continuously - each quiet tick counts its dt, so with
// 5 ms and 1 s the 200th consecutive quiet tick reports the lower level - and then to the highest
// lower level that is not itself quiet for hold_s (or whatever holds at its threshold). A value
// dithering at a threshold therefore raises the level once and never clears it.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/criterion.hpp"

namespace derail::monitor {

struct AlertThresholds {
  double caution_dq = 0.65;
  double warning_dq = 0.8;
  double critical_dq = 1.2;
  std::optional<double> flange_angle_deg;  // with friction: critical = min(critical_dq, Nadal)
  std::optional<double> friction;
  double clear_margin = 0.05;
  double hold_s = 1.0;
  double unloading_caution = 0.6;
  double unloading_warning = 0.9;
};

// Empty if valid, else "key: reason" (for the configuration loader).
std::string_view validate(const AlertThresholds& t);

// The critical Y/Q limit in force: min(critical_dq, nadal_limit(flange angle, friction)) when
// both are set and Nadal is defined, else critical_dq.
double critical_dq_limit(const AlertThresholds& t);

struct AlertPrediction {
  bool valid = false;
  double dq = 0.0;               // Y/Q predicted in the coming curve at the current speed
  double unloading = 0.0;        // largest dQ/Q0 predicted there
  double time_to_curve_s = 0.0;  // until the vehicle reaches it
};

// A criterion that drives the alert (CriteriaConfig::drivers), as the monitor hands it over.
struct CriterionAlert {
  bool drives = false;
  AlertLevel level = AlertLevel::warning;
  AlertReason reason = AlertReason::dq_now;
  double ratio = 0.0;  // value / limit: holds at >= 1, quiet below 1 - clear_margin
  double value = 0.0;  // what the alert shows as its value
  int wheel = -1;
};

struct AlertInputs {
  double dq = 0.0;  // largest processed Y/Q (DqProcessor::max_processed)
  int dq_wheel = -1;
  bool lifted = false;  // any wheel lifted within the window (DqProcessor::any_lifted)
  int lifted_wheel = -1;
  double unloading = 0.0;  // largest dQ/Q0 over the wheels
  int unloading_wheel = -1;
  bool inputs_lost = false;  // speed or geometry stale
  // The vehicle model reset within the last second, or its fault is latched (monitor.hpp): warning
  // at least, reason model_fault. A boolean condition: quiet only when false.
  bool model_fault = false;
  AlertPrediction prediction{};
  std::array<CriterionAlert, kCriterionCount> criteria{};  // by Criterion
};

struct AlertOutput {
  AlertLevel level = AlertLevel::normal;
  AlertReason reason = AlertReason::dq_now;
  // The value that drives the level, live: Y/Q for dq_now, inputs_lost and model_fault (the current Y/Q),
  // dQ/Q0 for wheel_unloading, 1 for wheel_lift, the predicted Y/Q for dq_predicted_ahead (the
  // predicted unloading if only that exceeds). At normal: the current Y/Q.
  double value = 0.0;
  int wheel = -1;  // its wheel, -1 for none (prediction, or no wheel known)
  // The Y/Q limit the displayed Y/Q is compared against: the lowest Y/Q threshold of the levels
  // above the current one (normal: caution_dq), at critical the critical limit in force.
  double dq_limit_in_force = 0.0;
  bool changed = false;  // level differs from the previous tick's (a reset starts at normal)
  // Time until the predicted exceedance while the dq_predicted_ahead condition holds, else nullopt.
  std::optional<double> time_to_limit_s;
  std::array<std::uint64_t, 4> ticks_per_level{};  // indexed by AlertLevel, since reset
};

class AlertLogic {
 public:
  explicit AlertLogic(const AlertThresholds& thresholds = {});

  void reset();
  // One tick of dt_s (non-finite or negative counts as 0: no hold time passes).
  const AlertOutput& update(const AlertInputs& in, double dt_s);

  const AlertOutput& output() const { return out_; }
  const AlertThresholds& thresholds() const { return t_; }
  double critical_limit() const { return critical_limit_; }

 private:
  AlertThresholds t_;
  double critical_limit_;
  AlertOutput out_{};
  std::array<double, 4> quiet_s_{};           // per level: how long it has been quiet without a break
  std::array<AlertReason, 4> last_reason_{};  // per level: its last condition that was not quiet
};

}  // namespace derail::monitor
