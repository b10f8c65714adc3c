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
  out_.dq_limit_in_force = std::min({t_.caution_dq, t_.warning_dq, critical_limit_});
  quiet_s_.fill(0.0);
  last_reason_.fill(AlertReason::dq_now);
}

const AlertOutput& AlertLogic::update(const AlertInputs& in, double dt_s) {
  const double dt = finite(dt_s) && dt_s > 0.0 ? dt_s : 0.0;
  const double m = t_.clear_margin;
  const AlertPrediction& p = in.prediction;
  const bool bad_value =
      !finite(in.dq) || !finite(in.unloading) || (p.valid && (!finite(p.dq) || !finite(p.unloading)));

  const Condition dq_pred = threshold(AlertLevel::caution, AlertReason::dq_predicted_ahead, p.dq, -1, t_.caution_dq, m);
  const Condition unl_pred =
      threshold(AlertLevel::caution, AlertReason::dq_predicted_ahead, p.unloading, -1, t_.unloading_caution, m);
  Condition predicted{AlertLevel::caution, AlertReason::dq_predicted_ahead, p.valid && (dq_pred.active || unl_pred.active),
                      !p.valid || (dq_pred.quiet && unl_pred.quiet),
                      (dq_pred.active || !unl_pred.active) ? p.dq : p.unloading, -1};

  // Highest level first; within a level in the tie order of the reasons, the driving criteria
  // after the levels' own Y/Q, lift and unloading.
  std::array<Condition, 9 + kCriterionCount> all{};
  std::size_t count = 0;
  const auto add = [&](const Condition& c) { all[count++] = c; };
  const auto add_criteria = [&](AlertLevel level) {
    for (const CriterionAlert& c : in.criteria) {
      if (!c.drives || c.level != level) continue;
      Condition x = threshold(level, c.reason, c.ratio, c.wheel, 1.0, m);
      x.value = c.value;
      add(x);
    }
  };
  add(threshold(AlertLevel::critical, AlertReason::dq_now, in.dq, in.dq_wheel, critical_limit_, m));
  add(flag(AlertLevel::critical, AlertReason::wheel_lift, in.lifted, 1.0, in.lifted_wheel));
  add_criteria(AlertLevel::critical);
  add(flag(AlertLevel::warning, AlertReason::model_fault, in.model_fault, in.dq, in.dq_wheel));
  add(threshold(AlertLevel::warning, AlertReason::dq_now, in.dq, in.dq_wheel, t_.warning_dq, m));
  add(threshold(AlertLevel::warning, AlertReason::wheel_unloading, in.unloading, in.unloading_wheel, t_.unloading_warning, m));
  add_criteria(AlertLevel::warning);
  add(threshold(AlertLevel::caution, AlertReason::dq_now, in.dq, in.dq_wheel, t_.caution_dq, m));
  add(threshold(AlertLevel::caution, AlertReason::wheel_unloading, in.unloading, in.unloading_wheel, t_.unloading_caution, m));
  add_criteria(AlertLevel::caution);
  add(predicted);
  add(flag(AlertLevel::caution, AlertReason::inputs_lost, in.inputs_lost || bad_value, in.dq, in.dq_wheel));
  const std::span<const Condition> conditions(all.data(), count);

  // What holds at the thresholds, and which levels are quiet (all their conditions and those of
  // the levels above below threshold minus margin).
  AlertLevel raw = AlertLevel::normal;
  std::array<bool, 4> quiet{true, true, true, true};
  for (const Condition& c : conditions) {
    if (c.active) raw = std::max(raw, c.level);
    if (!c.quiet) {
      for (std::size_t l = 1; l <= idx(c.level); ++l) quiet[l] = false;
    }
  }
  for (std::size_t l = 1; l < quiet_s_.size(); ++l) {
    // Capped: only the comparison with hold_s matters.
    quiet_s_[l] = quiet[l] ? std::min(quiet_s_[l] + dt, t_.hold_s + 1.0) : 0.0;
  }
  for (std::size_t l = 1; l < last_reason_.size(); ++l) {
    for (const Condition& c : conditions) {
      if (idx(c.level) == l && !c.quiet) {
        last_reason_[l] = c.reason;
        break;
      }
    }
  }

  // Rise at once; drop only through levels that have been quiet for the hold time.
  AlertLevel held = out_.level;
  while (held != AlertLevel::normal && quiet[idx(held)] && quiet_s_[idx(held)] + kTimeEps >= t_.hold_s) {
    held = static_cast<AlertLevel>(idx(held) - 1);
  }
  const AlertLevel level = std::max(raw, held);

  // The driving condition: active at this level, else not yet quiet, else the level's last one.
  const Condition* drive = nullptr;
  if (level != AlertLevel::normal) {
    for (const Condition& c : conditions) {
      if (c.level == level && c.active) {
        drive = &c;
        break;
      }
    }
    for (const Condition& c : conditions) {
      if (drive != nullptr) break;
      if (c.level == level && !c.quiet) drive = &c;
    }
    for (const Condition& c : conditions) {
      if (drive != nullptr) break;
      if (c.level == level && c.reason == last_reason_[idx(level)]) drive = &c;
    }
  }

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
  switch (level) {
    case AlertLevel::normal: out_.dq_limit_in_force = std::min({t_.caution_dq, t_.warning_dq, critical_limit_}); break;
    case AlertLevel::caution: out_.dq_limit_in_force = std::min(t_.warning_dq, critical_limit_); break;
    case AlertLevel::warning:
    case AlertLevel::critical: out_.dq_limit_in_force = critical_limit_; break;
  }
  out_.time_to_limit_s = predicted.active && finite(p.time_to_curve_s) && p.time_to_curve_s >= 0.0
                             ? std::optional<double>(p.time_to_curve_s)
                             : std::nullopt;
  ++out_.ticks_per_level[idx(level)];
  return out_;
}

}  // namespace derail::monitor
