#include "derail/monitor/alert_logic.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "derail/monitor/nadal.hpp"

namespace derail::monitor {

namespace {

// Hold times are sums of per-tick dt: 200 x 0.005 s may round to just under 1 s.
constexpr double kTimeEps = 1e-9;

bool finite(double x) { return std::isfinite(x); }

std::size_t idx(AlertLevel level) { return static_cast<std::size_t>(level); }

struct Condition {
  AlertLevel level;
  AlertReason reason;
  bool active;  // holds at its threshold
  bool quiet;   // below its threshold minus the clear margin
  double value;
  int wheel;
};

// A non-finite value is neither active nor quiet: it can neither raise nor clear a level (the
// inputs_lost condition catches it).
Condition threshold(AlertLevel level, AlertReason reason, double value, int wheel, double limit, double margin) {
  return {level, reason, finite(value) && value >= limit, finite(value) && value < limit - margin, value, wheel};
}

Condition flag(AlertLevel level, AlertReason reason, bool on, double value, int wheel) {
  return {level, reason, on, !on, value, wheel};
}

// Predicted Y/Q or predicted unloading ahead, as one caution condition.
Condition predicted_condition(const AlertPrediction& p, const AlertThresholds& t) {
  const double m = t.clear_margin;
  const Condition dq_pred = threshold(AlertLevel::caution, AlertReason::dq_predicted_ahead, p.dq, -1, t.caution_dq, m);
  const Condition unl_pred =
      threshold(AlertLevel::caution, AlertReason::dq_predicted_ahead, p.unloading, -1, t.unloading_caution, m);
  return {AlertLevel::caution,
          AlertReason::dq_predicted_ahead,
          p.valid && (dq_pred.active || unl_pred.active),
          !p.valid || (dq_pred.quiet && unl_pred.quiet),
          (dq_pred.active || !unl_pred.active) ? p.dq : p.unloading,
          -1};
}

struct Conditions {
  std::array<Condition, 9 + kCriterionCount> all{};
  std::size_t count = 0;
  void add(const Condition& c) { all[count++] = c; }
  // The criteria that drive the alert at this level, in the order of Criterion.
  void add_criteria(const AlertInputs& in, AlertLevel level, double margin) {
    for (const CriterionAlert& c : in.criteria) {
      if (!c.drives || c.level != level) continue;
      Condition x = threshold(level, c.reason, c.ratio, c.wheel, 1.0, margin);
      x.value = c.value;
      add(x);
    }
  }
  std::span<const Condition> span() const { return {all.data(), count}; }
};

// Highest level first; within a level in the tie order of the reasons, the driving criteria
// after the levels' own Y/Q, lift and unloading.
Conditions conditions_of(const AlertInputs& in, const Condition& predicted, const AlertThresholds& t,
                         double critical_limit) {
  const double m = t.clear_margin;
  const AlertPrediction& p = in.prediction;
  const bool bad_value =
      !finite(in.dq) || !finite(in.unloading) || (p.valid && (!finite(p.dq) || !finite(p.unloading)));
  Conditions c;
  c.add(threshold(AlertLevel::critical, AlertReason::dq_now, in.dq, in.dq_wheel, critical_limit, m));
  c.add(flag(AlertLevel::critical, AlertReason::wheel_lift, in.lifted, 1.0, in.lifted_wheel));
  c.add_criteria(in, AlertLevel::critical, m);
  c.add(flag(AlertLevel::warning, AlertReason::model_fault, in.model_fault, in.dq, in.dq_wheel));
  c.add(threshold(AlertLevel::warning, AlertReason::dq_now, in.dq, in.dq_wheel, t.warning_dq, m));
  c.add(threshold(AlertLevel::warning, AlertReason::wheel_unloading, in.unloading, in.unloading_wheel,
                  t.unloading_warning, m));
  c.add_criteria(in, AlertLevel::warning, m);
  c.add(threshold(AlertLevel::caution, AlertReason::dq_now, in.dq, in.dq_wheel, t.caution_dq, m));
  c.add(threshold(AlertLevel::caution, AlertReason::wheel_unloading, in.unloading, in.unloading_wheel,
                  t.unloading_caution, m));
  c.add_criteria(in, AlertLevel::caution, m);
  c.add(predicted);
  c.add(flag(AlertLevel::caution, AlertReason::inputs_lost, in.inputs_lost || bad_value, in.dq, in.dq_wheel));
  return c;
}

// What holds at the thresholds, and which levels are quiet (all their conditions and those of
// the levels above below threshold minus margin).
struct Standing {
  AlertLevel raw = AlertLevel::normal;
  std::array<bool, 4> quiet{true, true, true, true};
};

Standing standing_of(std::span<const Condition> conditions) {
  Standing s;
  for (const Condition& c : conditions) {
    if (c.active) s.raw = std::max(s.raw, c.level);
    if (!c.quiet) {
      for (std::size_t l = 1; l <= idx(c.level); ++l) s.quiet[l] = false;
    }
  }
  return s;
}

void count_quiet_time(std::array<double, 4>& quiet_s, const std::array<bool, 4>& quiet, double dt, double hold_s) {
  for (std::size_t l = 1; l < quiet_s.size(); ++l) {
    // Capped: only the comparison with hold_s matters.
    quiet_s[l] = quiet[l] ? std::min(quiet_s[l] + dt, hold_s + 1.0) : 0.0;
  }
}

// Per level, the reason of its first condition not quiet on this tick (kept while all are quiet).
void note_last_reasons(std::array<AlertReason, 4>& last_reason, std::span<const Condition> conditions) {
  for (std::size_t l = 1; l < last_reason.size(); ++l) {
    for (const Condition& c : conditions) {
      if (idx(c.level) == l && !c.quiet) {
        last_reason[l] = c.reason;
        break;
      }
    }
  }
}

// Rise at once; drop only through levels that have been quiet for the hold time.
AlertLevel held_level(AlertLevel held, const std::array<bool, 4>& quiet, const std::array<double, 4>& quiet_s,
                      double hold_s) {
  while (held != AlertLevel::normal && quiet[idx(held)] && quiet_s[idx(held)] + kTimeEps >= hold_s) {
    held = static_cast<AlertLevel>(idx(held) - 1);
  }
  return held;
}

// The driving condition: active at this level, else not yet quiet, else the level's last one.
const Condition* driving_condition(std::span<const Condition> conditions, AlertLevel level, AlertReason last) {
  if (level == AlertLevel::normal) return nullptr;
  for (const Condition& c : conditions) {
    if (c.level == level && c.active) return &c;
  }
  for (const Condition& c : conditions) {
    if (c.level == level && !c.quiet) return &c;
  }
  for (const Condition& c : conditions) {
    if (c.level == level && c.reason == last) return &c;
  }
  return nullptr;
}

// The lowest Y/Q threshold of the levels above this one; at critical the critical limit.
double dq_limit_in_force(AlertLevel level, const AlertThresholds& t, double critical_limit) {
  switch (level) {
    case AlertLevel::normal: return std::min({t.caution_dq, t.warning_dq, critical_limit});
    case AlertLevel::caution: return std::min(t.warning_dq, critical_limit);
    case AlertLevel::warning:
    case AlertLevel::critical: break;
  }
  return critical_limit;
}

}  // namespace

std::string_view validate(const AlertThresholds& t) {
  auto positive = [](double x) { return finite(x) && x > 0.0; };
  if (!positive(t.caution_dq)) return "caution_dq: must be finite and > 0";
  if (!finite(t.warning_dq) || t.warning_dq < t.caution_dq) return "warning_dq: must be finite and >= caution_dq";
  if (!finite(t.critical_dq) || t.critical_dq < t.warning_dq) return "critical_dq: must be finite and >= warning_dq";
  if (t.flange_angle_deg.has_value() != t.friction.has_value()) {
    return t.flange_angle_deg ? "friction: must be set together with flange_angle_deg"
                              : "flange_angle_deg: must be set together with friction";
  }
  if (t.flange_angle_deg) {
    if (!finite(*t.flange_angle_deg) || *t.flange_angle_deg <= 0.0 || *t.flange_angle_deg >= 90.0) {
      return "flange_angle_deg: must be > 0 and < 90";
    }
    if (!finite(*t.friction) || *t.friction < 0.0) return "friction: must be finite and >= 0";
    if (!(nadal_limit(*t.flange_angle_deg, *t.friction) > 0.0)) {
      return "friction: too high for this flange angle (Nadal limit <= 0)";
    }
  }
  if (!finite(t.clear_margin) || t.clear_margin < 0.0 || t.clear_margin >= t.caution_dq) {
    return "clear_margin: must be >= 0 and < caution_dq";
  }
  if (!finite(t.hold_s) || t.hold_s < 0.0) return "hold_s: must be finite and >= 0";
  if (!positive(t.unloading_caution) || t.unloading_caution > 1.0) return "unloading_caution: must be > 0 and <= 1";
  if (!finite(t.unloading_warning) || t.unloading_warning < t.unloading_caution || t.unloading_warning > 1.0) {
    return "unloading_warning: must be >= unloading_caution and <= 1";
  }
  return {};
}

double critical_dq_limit(const AlertThresholds& t) {
  if (t.flange_angle_deg && t.friction) {
    const double nadal = nadal_limit(*t.flange_angle_deg, *t.friction);
    if (finite(nadal) && nadal > 0.0) return std::min(t.critical_dq, nadal);
  }
  return t.critical_dq;
}

AlertLogic::AlertLogic(const AlertThresholds& thresholds)
    : t_(thresholds), critical_limit_(critical_dq_limit(thresholds)) {
  reset();
}

void AlertLogic::reset() {
  out_ = AlertOutput{};
  out_.dq_limit_in_force = dq_limit_in_force(AlertLevel::normal, t_, critical_limit_);
  quiet_s_.fill(0.0);
  last_reason_.fill(AlertReason::dq_now);
}

const AlertOutput& AlertLogic::update(const AlertInputs& in, double dt_s) {
  const double dt = finite(dt_s) && dt_s > 0.0 ? dt_s : 0.0;
  const Condition predicted = predicted_condition(in.prediction, t_);
  const Conditions all = conditions_of(in, predicted, t_, critical_limit_);
  const std::span<const Condition> conditions = all.span();

  const Standing standing = standing_of(conditions);
  count_quiet_time(quiet_s_, standing.quiet, dt, t_.hold_s);
  note_last_reasons(last_reason_, conditions);
  const AlertLevel level = std::max(standing.raw, held_level(out_.level, standing.quiet, quiet_s_, t_.hold_s));
  const Condition* drive = driving_condition(conditions, level, last_reason_[idx(level)]);

  out_.changed = level != out_.level;
  out_.level = level;
  if (drive != nullptr) {
    out_.reason = drive->reason;
    out_.value = drive->value;
    out_.wheel = drive->wheel;
  } else {
    out_.reason = AlertReason::dq_now;
    out_.value = in.dq;
    out_.wheel = in.dq_wheel;
  }
  out_.dq_limit_in_force = dq_limit_in_force(level, t_, critical_limit_);
  const AlertPrediction& p = in.prediction;
  out_.time_to_limit_s = predicted.active && finite(p.time_to_curve_s) && p.time_to_curve_s >= 0.0
                             ? std::optional<double>(p.time_to_curve_s)
                             : std::nullopt;
  ++out_.ticks_per_level[idx(level)];
  return out_;
}

}  // namespace derail::monitor
