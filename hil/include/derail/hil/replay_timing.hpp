#pragma once
// The arithmetic of a timed replay, as pure functions (unit-tested without a bus).
//
// Frame k of a log goes at start + (t_k - t_0) on CLOCK_MONOTONIC: absolute deadlines from one
// start instant, so a late wake-up never shifts the frames after it. The kernel stamps received
// frames on CLOCK_REALTIME (SO_TIMESTAMPNS, as candump does), so the start instant is also taken
// on that clock; a received frame's time in the input log's time base is then
// rx - start_realtime + t_0.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

namespace derail::hil {

// Timing of one replay: actual send time - scheduled time, per frame (or DDS sample) sent.
struct ReplayTiming {
  std::uint64_t frames_sent = 0, send_failures = 0;
  double p50_us = 0, p99_us = 0, max_us = 0;
};

// One replay's start instant on both clocks, and the log time it stands for.
struct ReplayTimeBase {
  std::int64_t start_monotonic_ns = 0;  // CLOCK_MONOTONIC: scheduling, send-time measurement
  std::int64_t start_realtime_ns = 0;   // the same instant on CLOCK_REALTIME: receive timestamps
  std::int64_t log_t0_ns = 0;           // the input log's first timestamp
};

// When the frame logged at log_time_ns is due, on CLOCK_MONOTONIC.
constexpr std::int64_t scheduled_monotonic_ns(std::int64_t log_time_ns, const ReplayTimeBase& base) {
  return base.start_monotonic_ns + (log_time_ns - base.log_t0_ns);
}

// A kernel receive time (CLOCK_REALTIME) in the input log's time base.
constexpr std::int64_t to_log_time_ns(std::int64_t rx_realtime_ns, const ReplayTimeBase& base) {
  return rx_realtime_ns - base.start_realtime_ns + base.log_t0_ns;
}

// The time base of a replay that starts lead_ns from now (now_* read by the caller, once).
constexpr ReplayTimeBase time_base_from(std::int64_t now_monotonic_ns, std::int64_t now_realtime_ns,
                                        std::int64_t lead_ns, std::int64_t log_t0_ns) {
  return {now_monotonic_ns + lead_ns, now_realtime_ns + lead_ns, log_t0_ns};
}

// Offsets from t_0 in log order; a frame logged earlier than its predecessor (an unsorted log)
// goes right after it: the schedule never goes back, and the frames keep their order.
constexpr void schedule_offsets_ns(std::span<const std::int64_t> log_times_ns, std::span<std::int64_t> out) {
  std::int64_t last = 0;
  for (std::size_t k = 0; k < log_times_ns.size() && k < out.size(); ++k) {
    const std::int64_t offset = log_times_ns[k] - log_times_ns[0];
    last = std::max(last, offset);
    out[k] = last;
  }
}

// One past the last event due at now_offset_ns, from `begin` (offsets ascending): every frame
// due at a wake-up goes in the same batch.
constexpr std::size_t due_end(std::span<const std::int64_t> sorted_offsets_ns, std::size_t begin,
                              std::int64_t now_offset_ns) {
  std::size_t end = begin;
  while (end < sorted_offsets_ns.size() && sorted_offsets_ns[end] <= now_offset_ns) ++end;
  return end;
}

// Where loop `loop` (0-based) of a log replayed several times starts, from t_0: one log length
// plus one mean frame interval per loop, so the last frame of a loop and the first of the next
// do not coincide.
constexpr std::int64_t loop_start_offset_ns(std::int64_t first_ns, std::int64_t last_ns, std::size_t frames,
                                            std::size_t loop) {
  const std::int64_t span = last_ns - first_ns;
  const std::int64_t gap = frames > 1 ? span / static_cast<std::int64_t>(frames - 1) : 1'000'000;
  return static_cast<std::int64_t>(loop) * (span + std::max<std::int64_t>(gap, 1));
}

// Nearest-rank percentile (p in [0, 1]) of values sorted ascending; 0 for none.
constexpr std::int64_t nearest_rank(std::span<const std::int64_t> sorted, double p) {
  if (sorted.empty()) return 0;
  const double rank = p * static_cast<double>(sorted.size());
  std::size_t k = static_cast<std::size_t>(rank);
  if (static_cast<double>(k) < rank) ++k;  // ceil
  k = std::clamp<std::size_t>(k, 1, sorted.size());
  return sorted[k - 1];
}

// The timing errors of a whole run in fixed memory (a day's replay sends ~10^8 frames): counts
// in bins of 1 µs below 1 ms, then of 10 µs, 100 µs, ... 1 s in the decades up to 1000 s (so a
// bin is at most 1 % of its value), one bin beyond; the exact largest error aside. A
// percentile is the nearest rank's bin, given as its midpoint (never above the largest error):
// within 0.5 µs below 1 ms, within 0.5 % above. An error below 0 (never: a frame goes when it is
// due) counts as 0. 6 401 counters, 51 KB, whatever the run's length.
class TimingHistogram {
 public:
  static constexpr std::size_t kLinearBins = 1000;  // 0 .. 999 µs
  static constexpr std::size_t kDecadeBins = 900;   // 100 .. 999 units of 10^d µs
  static constexpr std::size_t kDecades = 6;        // 1 ms .. 1000 s
  static constexpr std::size_t kBins = kLinearBins + kDecades * kDecadeBins + 1;

  constexpr void add(std::int64_t error_ns) {
    const std::int64_t ns = std::max<std::int64_t>(error_ns, 0);
    ++bins_[bin_of(ns)];
    ++count_;
    if (count_ == 1 || ns > max_ns_) max_ns_ = ns;
  }
  constexpr std::uint64_t count() const { return count_; }
  constexpr std::int64_t max_ns() const { return count_ == 0 ? 0 : max_ns_; }

  // The nearest-rank percentile (p in [0, 1]) in ns, at the bin's resolution; 0 for none.
  constexpr double percentile_ns(double p) const {
    if (count_ == 0) return 0.0;
    const double rank = p * static_cast<double>(count_);
    std::uint64_t k = static_cast<std::uint64_t>(rank);
    if (static_cast<double>(k) < rank) ++k;  // ceil
    k = std::clamp<std::uint64_t>(k, 1, count_);
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      seen += bins_[b];
      if (seen >= k) return std::min(midpoint_ns(b), static_cast<double>(max_ns_));
    }
    return static_cast<double>(max_ns_);
  }

  // p50 / p99 / max into `timing` (µs).
  constexpr void summarise(ReplayTiming& timing) const {
    timing.p50_us = percentile_ns(0.50) * 1e-3;
    timing.p99_us = percentile_ns(0.99) * 1e-3;
    timing.max_us = static_cast<double>(max_ns()) * 1e-3;
  }

  static constexpr std::size_t bin_of(std::int64_t ns) {
    std::int64_t us = ns / 1000;
    if (us < static_cast<std::int64_t>(kLinearBins)) return static_cast<std::size_t>(us);
    std::int64_t unit = 1;
    for (std::size_t d = 0; d < kDecades; ++d) {
      unit *= 10;
      if (us < 1000 * unit) return kLinearBins + d * kDecadeBins + static_cast<std::size_t>(us / unit - 100);
    }
    return kBins - 1;
  }
  // The middle of a bin, in ns (the last bin, unbounded: its lower edge, 1000 s).
  static constexpr double midpoint_ns(std::size_t bin) {
    if (bin < kLinearBins) return (static_cast<double>(bin) + 0.5) * 1e3;
    if (bin == kBins - 1) return 1e12;
    const std::size_t d = (bin - kLinearBins) / kDecadeBins;
    double unit_us = 10;
    for (std::size_t i = 0; i < d; ++i) unit_us *= 10;
    const double lower_us = static_cast<double>((bin - kLinearBins) % kDecadeBins + 100) * unit_us;
    return (lower_us + unit_us / 2) * 1e3;
  }

 private:
  std::uint64_t bins_[kBins] = {};
  std::uint64_t count_ = 0;
  std::int64_t max_ns_ = 0;
};

// p50 / p99 / max of the timing errors (ns) into `timing` (µs). Sorts errors_ns in place.
inline void summarise_timing_errors(std::span<std::int64_t> errors_ns, ReplayTiming& timing) {
  std::sort(errors_ns.begin(), errors_ns.end());
  const auto us = [](std::int64_t ns) { return static_cast<double>(ns) * 1e-3; };
  timing.p50_us = us(nearest_rank(errors_ns, 0.50));
  timing.p99_us = us(nearest_rank(errors_ns, 0.99));
  timing.max_us = errors_ns.empty() ? 0.0 : us(errors_ns.back());
}

}  // namespace derail::hil
