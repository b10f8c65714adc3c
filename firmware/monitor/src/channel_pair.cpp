#include "derail/monitor/channel_pair.hpp"

#include <cstdint>

namespace derail::monitor {

bool PendingInputs::push(const Entry& e) {
  if (count_ == kCapacity) {
    ++overflowed_;
    return false;
  }
  ring_[(first_ + count_) % kCapacity] = e;
  ++count_;
  inputs_ += e.refused > 0 ? e.refused : 1;
  return true;
}

bool PendingInputs::push_refused() {
  if (count_ > 0) {
    Entry& last = ring_[(first_ + count_ - 1) % kCapacity];
    if (last.refused > 0 && last.refused < UINT16_MAX) {
      ++last.refused;
      ++inputs_;
      return true;
    }
  }
  return push(Entry{InputSample{}, 1});
}

void PendingInputs::deliver(std::size_t n, Monitor& monitor, std::int64_t now_ns, InputDigest& digest) {
  while (n > 0 && count_ > 0) {
    Entry& e = ring_[first_];
    if (e.refused > 0) {
      monitor.reject(now_ns);
      digest.add_refused();
      --e.refused;
    } else {
      monitor.receive(e.sample, now_ns);
      digest.add(e.sample);
    }
    --n;
    --inputs_;
    if (e.refused == 0) {
      first_ = (first_ + 1) % kCapacity;
      --count_;
    }
  }
}

void PairedChannel::run(std::uint32_t tick, std::size_t inputs) {
  const std::int64_t now_ns = pair_tick_time_ns(tick);
  digest_.begin_tick();
  pending_.deliver(inputs < pending_.size() ? inputs : pending_.size(), monitor_, now_ns, digest_);
  report_ = monitor_.tick(now_ns);
  record_ = make_check(tick, digest_, report_, monitor_.vehicle());
}

const TickReport& MasterChannel::tick() {
  run(ticks_, pending_.size());
  history_[ticks_ % kHistory] = record_;
  safe_speed_kmh_[ticks_ % kHistory] = report_.safe_speed_kmh;
  ++ticks_;
  check_.on_period();
  apply_pair_verdict(check_.verdict(), check_.config(), report_);
  return report_;
}

void MasterChannel::on_checker_record(const ChannelCheck& checker) {
  // A record of a tick not run yet, or older than the history: out of step (own.tick differs).
  const bool known = checker.tick < ticks_ && ticks_ - checker.tick <= kHistory;
  const std::size_t slot = checker.tick % kHistory;
  ChannelCheck own = known ? history_[slot] : ChannelCheck{};
  if (!known) own.tick = checker.tick + 1;
  check_.compare(checker, own, known ? safe_speed_kmh_[slot] : 0.0);
}

const TickReport& CheckerChannel::on_master_record(const ChannelCheck& master) {
  // The record before this one was lost: its tick runs on the count this one repeats, uncompared
  // (the running digest and the model state of this tick cover it). What arrived here is handed
  // up to what the master consumed: fewer means an input this channel never saw.
  if (next_tick_ > 0 && master.tick == next_tick_ + 1) run(next_tick_, master.previous_input_count);
  run(master.tick, master.input_count);
  next_tick_ = master.tick + 1;
  check_.compare(master, record_, report_.safe_speed_kmh);
  apply_pair_verdict(check_.verdict(), check_.config(), report_);
  return report_;
}

}  // namespace derail::monitor
