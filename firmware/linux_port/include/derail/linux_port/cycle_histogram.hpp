#pragma once
// Cycle-time and wake-up-latency statistics of the live loop, cyclictest style: a fixed histogram
// of 1 us bins (no heap, O(1) per sample), percentiles on demand.
#include <array>
#include <cstdint>

namespace derail::linux_port {

class CycleHistogram {
 public:
  static constexpr int kBins = 20000;  // 0 .. 19.999 ms; longer samples land in the last bin

  void add_ns(std::int64_t ns) {
    const std::int64_t us = ns < 0 ? 0 : ns / 1000;
    ++bins_[static_cast<unsigned>(us < kBins ? us : kBins - 1)];
    ++count_;
    if (ns > max_ns_) max_ns_ = ns;
  }
  std::uint64_t count() const { return count_; }
  std::int64_t max_ns() const { return max_ns_; }
  // Samples in [us, us + 1) microseconds (the last bin: us and longer); 0 outside 0..kBins-1.
  std::uint32_t bin_count(int us) const { return us < 0 || us >= kBins ? 0U : bins_[static_cast<unsigned>(us)]; }
  // The smallest bin edge (us) below which at least fraction p of the samples lie.
  std::uint32_t percentile_us(double p) const {
    if (count_ == 0) return 0;
    // NOLINTNEXTLINE(bugprone-incorrect-roundings): p * count_ is not negative; the report's figures
    const auto target = static_cast<std::uint64_t>(p * static_cast<double>(count_) + 0.5);
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
      seen += bins_[static_cast<unsigned>(i)];
      if (seen >= target && seen > 0) return static_cast<std::uint32_t>(i);
    }
    return kBins;
  }

 private:
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace derail::linux_port
