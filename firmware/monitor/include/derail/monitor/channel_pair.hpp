#pragma once
// The two roles of a monitor in a two-channel pair (docs/safety.md), around its Monitor and
// whatever transport feeds it. Both buffer what arrives and hand a tick its inputs at the tick's
// time, so that an input's age is the same in both channels.
//   The master ticks on its own clock, consuming all that came since its last tick, and publishes
//   its record of the tick (ChannelCheck).
//   The checker runs each of the master's ticks when the master's record of it arrives, on exactly
//   the inputs the record says the master consumed (the oldest it holds), and publishes its own.
// Each compares the other's records with its own (CrossCheck), so both see a disagreement, and
// both put the pair's safe state on their reports. A paired monitor's time is its tick number
// (pair_tick_time_ns), the same in both channels whatever their clocks read.
// Freestanding: no heap, no exceptions.
#include <array>
#include <cstddef>
#include <cstdint>

#include "derail/monitor/channel_check.hpp"
#include "derail/monitor/cross_check.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::monitor {

// The largest missing-record limit a pair may be configured with: the records and inputs a late
// channel's partner holds meanwhile fit the queues below.
inline constexpr std::uint32_t kMaxMissingPeriods = 60;

inline constexpr std::int64_t pair_tick_time_ns(std::uint32_t tick) {
  return (static_cast<std::int64_t>(tick) + 1) * Monitor::kTick_ns;
}

// Inputs waiting for their tick, oldest first. Refused messages in a row wait as one entry with
// their count (a CRC storm between two good frames). A full queue refuses (and counts) what comes.
class PendingInputs {
 public:
  // Entries: > 1 s of every input frame at its rate, or kMaxMissingPeriods ticks with the good
  // frames of a CRC storm between its runs of refusals: what a checker holds while its master's
  // record is late. (The Cortex-M7 image holds a paired core in its RAM.)
  static constexpr std::size_t kCapacity = 192;

  bool push(const InputSample& s) { return push(Entry{s, 0}); }
  bool push_refused();
  // Inputs waiting (each refused message counts).
  std::size_t size() const { return inputs_; }
  std::uint64_t overflowed() const { return overflowed_; }
  // Hands the oldest n to the monitor at now_ns, folding each into `digest`; n <= size().
  void deliver(std::size_t n, Monitor& monitor, std::int64_t now_ns, InputDigest& digest);

 private:
  struct Entry {
    InputSample sample;
    std::uint16_t refused = 0;  // > 0: that many refused messages, no sample
  };
  bool push(const Entry& e);

  std::array<Entry, kCapacity> ring_{};
  std::size_t first_ = 0;
  std::size_t count_ = 0;   // entries
  std::size_t inputs_ = 0;  // inputs in them
  std::uint64_t overflowed_ = 0;
};

// What both roles hold and do alike: the monitor, the comparison, the inputs waiting, the running
// digest, the last record and report.
class PairedChannel {
 public:
  void receive(const InputSample& s) { pending_.push(s); }
  void refuse() { pending_.push_refused(); }
  // The other channel's record could not be used (its transport refused it): counted.
  void refuse_record() { check_.refuse_record(); }
  // This channel's record of the last tick it ran, to publish.
  const ChannelCheck& record() const { return record_; }
  const PairVerdict& verdict() const { return check_.verdict(); }
  const PendingInputs& pending() const { return pending_; }

 protected:
  PairedChannel(Monitor& monitor, const CrossCheckConfig& config) : monitor_(monitor), check_(config) {}
  // Runs tick `tick` on the oldest `inputs` waiting (fewer if fewer came) and makes its record.
  void run(std::uint32_t tick, std::size_t inputs);

  Monitor& monitor_;
  CrossCheck check_;
  PendingInputs pending_;
  InputDigest digest_;
  ChannelCheck record_;
  TickReport report_;
};

class MasterChannel : public PairedChannel {
 public:
  MasterChannel(Monitor& monitor, const CrossCheckConfig& config = {}) : PairedChannel(monitor, lagged(config)) {}

  // One tick (its port calls it every period) on everything that came since the last: the report
  // with the pair's verdict on it.
  const TickReport& tick();
  // The checker's record of one of this channel's recent ticks.
  void on_checker_record(const ChannelCheck& checker);

 private:
  // The checker is one tick behind, more while a record is late (up to kMaxMissingPeriods); older
  // is out of step.
  static constexpr std::size_t kHistory = 64;
  // The checker's record of a tick comes a period after it: the master counts from there.
  static CrossCheckConfig lagged(CrossCheckConfig c) {
    ++c.max_missing_periods;
    return c;
  }

  std::array<ChannelCheck, kHistory> history_{};
  std::array<double, kHistory> safe_speed_kmh_{};
  std::uint32_t ticks_ = 0;
};

class CheckerChannel : public PairedChannel {
 public:
  CheckerChannel(Monitor& monitor, const CrossCheckConfig& config = {}) : PairedChannel(monitor, config) {}

  // The master's record of a tick: that tick run here on the same inputs, compared, and the report
  // with the pair's verdict on it. A record naming more inputs than arrived here is a disagreement.
  const TickReport& on_master_record(const ChannelCheck& master);
  // One period of this channel's own clock (the missing-record limit counts these).
  void on_period() { check_.on_period(); }

 private:
  std::uint32_t next_tick_ = 0;
};

}  // namespace derail::monitor
