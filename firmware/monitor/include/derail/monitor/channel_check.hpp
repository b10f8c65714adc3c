#pragma once
// What a channel of a two-channel pair says about one tick (docs/safety.md): how many inputs the
// tick consumed (and the tick before it: a single lost record can be bridged), all inputs consumed
// since start as one running digest, and what the tick concluded, each as a hash. The master channel publishes its
// record; the checker runs the same tick on the same inputs and compares its own record with it.
// The monitor is bit-identical across targets, so any difference is a fault of one channel.
// Freestanding: no heap, no exceptions.
#include <cstdint>

#include "derail/model/fnv1a.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/monitor/input_sample.hpp"
#include "derail/monitor/tick_report.hpp"

namespace derail::monitor {

struct ChannelCheck {
  std::uint32_t tick = 0;                  // the tick's number since start
  std::uint16_t input_count = 0;           // inputs it consumed (samples and refused messages)
  std::uint16_t previous_input_count = 0;  // inputs the tick before it consumed
  std::uint32_t inputs_digest = 0;         // of every input consumed since start, in order
  std::uint32_t report_hash = 0;           // of the tick's decision: alert, advisory, Y/Q, criteria
  std::uint32_t state_hash = 0;            // of the model's state after the tick

  friend bool operator==(const ChannelCheck&, const ChannelCheck&) = default;
};

// The inputs consumed, folded in the order they reach the monitor: a sample by the bits of its
// values (what the core judges, whatever transport carried it), a refused message as such. The
// digest runs from start; the count is the current tick's.
class InputDigest {
 public:
  void add(const InputSample& sample);
  void add_refused();
  void begin_tick() {
    previous_count_ = count_;
    count_ = 0;
  }
  std::uint16_t count() const { return count_; }
  std::uint16_t previous_count() const { return previous_count_; }
  std::uint32_t value() const { return fold32(hash_.h); }

  static std::uint32_t fold32(std::uint64_t h) { return static_cast<std::uint32_t>(h ^ (h >> 32)); }

 private:
  model::Fnv1a hash_;
  std::uint16_t count_ = 0;
  std::uint16_t previous_count_ = 0;
};

// The decision of a tick: what the train is told (level, reason, value, wheel, time to limit,
// advisory, Y/Q per wheel, criteria) and nothing a port measures about itself (cycle times,
// overruns, its transport's health), which two sound channels need not share.
std::uint32_t report_hash(const TickReport& report);
// Every state of the model, by its bits.
std::uint32_t state_hash(const model::Vehicle& vehicle);

ChannelCheck make_check(std::uint32_t tick, const InputDigest& inputs, const TickReport& report,
                        const model::Vehicle& vehicle);

}  // namespace derail::monitor
