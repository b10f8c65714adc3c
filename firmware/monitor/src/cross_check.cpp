#include "derail/monitor/cross_check.hpp"

namespace derail::monitor {

const char* to_string(Disagreement d) {
  switch (d) {
    case Disagreement::none: return "none";
    case Disagreement::inputs: return "inputs";
    case Disagreement::decision: return "decision";
    case Disagreement::model_state: return "model_state";
    case Disagreement::check_missing: return "check_missing";
    case Disagreement::out_of_step: return "out_of_step";
  }
  return "unknown";
}

void CrossCheck::fail(Disagreement cause, std::uint32_t tick) {
  if (verdict_.failed()) return;  // latched: the first cause stays
  verdict_.cause = cause;
  verdict_.tick = tick;
}

void CrossCheck::on_period() {
  if (verdict_.failed()) return;
  // Before the master's first record the pair has not started: a channel may boot later.
  if (started_ && ++periods_without_record_ > config_.max_missing_periods)
    fail(Disagreement::check_missing, next_tick_);
}

void CrossCheck::compare(const ChannelCheck& master, const ChannelCheck& own, double own_safe_speed_kmh) {
  if (verdict_.failed()) return;
  periods_without_record_ = 0;
  const bool follows = master.tick == next_tick_ || master.tick == next_tick_ + 1;  // one record lost
  if ((started_ && !follows) || own.tick != master.tick) {
    fail(Disagreement::out_of_step, master.tick);
    return;
  }
  started_ = true;
  next_tick_ = master.tick + 1;
  if (own.input_count != master.input_count || own.inputs_digest != master.inputs_digest) {
    fail(Disagreement::inputs, master.tick);
  } else if (own.report_hash != master.report_hash) {
    fail(Disagreement::decision, master.tick);
  } else if (own.state_hash != master.state_hash) {
    fail(Disagreement::model_state, master.tick);
  } else {
    ++verdict_.agreed_ticks;
    verdict_.has_agreed = true;
    verdict_.agreed_safe_speed_kmh = own_safe_speed_kmh;
  }
}

void apply_pair_verdict(const PairVerdict& verdict, const CrossCheckConfig& config, TickReport& report) {
  if (!verdict.failed()) return;
  AlertOutput& a = report.alert;
  const AlertLevel before = a.level;
  if (a.level < config.safe_level) a.level = config.safe_level;
  a.reason = AlertReason::channel_disagreement;
  a.changed = a.changed || a.level != before;
  report.alert_due = report.alert_due || a.level != before;
  report.fault = MonitorFault::channel_disagreement;
  const double held = verdict.has_agreed ? verdict.agreed_safe_speed_kmh : 0.0;
  if (report.safe_speed_kmh > held) report.safe_speed_kmh = held;
  report.advisory.safe_speed_kmh = report.safe_speed_kmh;
}

}  // namespace derail::monitor
