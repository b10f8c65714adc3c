#pragma once
// A fixed-capacity ring of samples, newest last: the history a sliding window reads. Pushing
// beyond the capacity drops the oldest. No heap, no exceptions.
//
// A window over distance or time holds a bounded number of entries at any speed by binning:
// push_or_merge() lets the newest entry absorb a new sample while that entry spans less than a
// minimum (window / kBinsPerWindow) and the two merge (same validity, say). Samples that each span
// the minimum or more are kept one per entry, exactly; slower ones share entries of about the
// minimum span. A window then needs at most kBinsPerWindow + 2 entries, whatever the speed.
#include <array>
#include <cstddef>

namespace derail::monitor {

// A binned window's entries span at least its window / kBinsPerWindow (push_or_merge).
inline constexpr std::size_t kBinsPerWindow = 120;
// Capacity of a binned window: kBinsPerWindow + 2, and room for entries cut short by a change of
// validity.
inline constexpr std::size_t kBinnedWindowCapacity = 128;

template <class Sample, std::size_t Capacity>
class SampleRing {
 public:
  static constexpr std::size_t kCapacity = Capacity;

  void clear() {
    next_ = 0;
    count_ = 0;
  }
  void push(const Sample& s) {
    ring_[next_] = s;
    next_ = (next_ + 1) % Capacity;
    if (count_ < Capacity) ++count_;
  }
  // Sample needs `double span() const`, `bool can_merge(const Sample&) const` and
  // `void merge(const Sample&)` (the span grows by the other's).
  void push_or_merge(const Sample& s, double min_span) {
    if (count_ > 0) {
      Sample& newest = ring_[(next_ + Capacity - 1) % Capacity];
      if (newest.span() < min_span && newest.can_merge(s)) {
        newest.merge(s);
        return;
      }
    }
    push(s);
  }
  std::size_t size() const { return count_; }
  // k = 0 is the newest sample, k = size() - 1 the oldest.
  const Sample& back(std::size_t k) const { return ring_[(next_ + Capacity - 1 - k) % Capacity]; }

 private:
  std::array<Sample, Capacity> ring_{};
  std::size_t next_ = 0;
  std::size_t count_ = 0;
};

}  // namespace derail::monitor
