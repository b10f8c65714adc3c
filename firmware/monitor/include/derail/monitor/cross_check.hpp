#pragma once
// One channel's comparison of the other's records with its own (docs/safety.md), and the pair's
// verdict. A difference in the inputs consumed, the decision or the model state, the other's
// record missing for more than max_missing_periods of this channel's own periods, or the other
// out of step (a tick number repeated, gone back, or more than one record skipped: one lost record
// is bridged, since the running input digest and the model state carry its tick) latches the
// pair's safe state until restart. Which channel is at fault is not decided.
// Freestanding: no heap, no exceptions, a few words of state.
#include <cstdint>

#include "derail/monitor/alert_level.hpp"
#include "derail/monitor/channel_check.hpp"

namespace derail::monitor {

struct CrossCheckConfig {
  std::uint32_t max_missing_periods = 2;        // periods without the master's record before the pair fails
  AlertLevel safe_level = AlertLevel::warning;  // the level the pair's safe state raises at least
};

enum class Disagreement : std::uint8_t {
  none = 0,
  inputs,         // the tick consumed other inputs (or an input one channel never received)
  decision,       // the same inputs gave another decision
  model_state,    // the same inputs gave another model state
  check_missing,  // the master's record did not come within the limit
  out_of_step,    // the master's tick numbers do not follow on
};
const char* to_string(Disagreement d);

struct PairVerdict {
  Disagreement cause = Disagreement::none;  // the first disagreement; none while the pair agrees
  std::uint32_t tick = 0;                   // the tick it was found at
  std::uint64_t agreed_ticks = 0;           // ticks compared and found equal
  bool has_agreed = false;
  double agreed_safe_speed_kmh = 0.0;  // the advisory at the last tick both agreed on
  bool failed() const { return cause != Disagreement::none; }
};

class CrossCheck {
 public:
  explicit CrossCheck(const CrossCheckConfig& config = {}) : config_(config) {}

  // One period of the checker's own clock passed (its port calls this every 5 ms, whether a
  // master record came or not).
  void on_period();
  // The other channel's record of a tick and this channel's own of the same tick, and this
  // channel's advisory at it.
  void compare(const ChannelCheck& other, const ChannelCheck& own, double own_safe_speed_kmh);
  // The master's record could not be used (its transport refused it): counted, not a fault by
  // itself; the missing-record limit decides.
  void refuse_record() { ++refused_records_; }

  const PairVerdict& verdict() const { return verdict_; }
  std::uint64_t refused_records() const { return refused_records_; }
  const CrossCheckConfig& config() const { return config_; }

 private:
  void fail(Disagreement cause, std::uint32_t tick);

  CrossCheckConfig config_;
  PairVerdict verdict_;
  std::uint32_t periods_without_record_ = 0;
  std::uint32_t next_tick_ = 0;
  bool started_ = false;
  std::uint64_t refused_records_ = 0;
};

// The pair's safe state on a tick's report, once the pair failed: the level at least the
// configured one with reason channel_disagreement, the advisory at the last agreed safe speed
// (0 if the pair never agreed), the health's fault channel_disagreement, held until restart. A pair that agrees leaves
// the report as it is.
void apply_pair_verdict(const PairVerdict& verdict, const CrossCheckConfig& config, TickReport& report);

}  // namespace derail::monitor
