#pragma once
// Lock-free single-producer / single-consumer ring: how the DDS I/O thread hands samples to and
// from the 200 Hz thread without locks, blocking or heap (dds_write/dds_take may allocate, so
// they stay on the I/O thread), and how a microcontroller's CAN receive interrupt hands frames to
// the tick (firmware/m7). Exactly one thread (or interrupt handler) calls try_push, exactly one
// calls try_pop. Storage is inline: no allocation after construction. Freestanding: only
// word-sized atomics (lock-free on x86-64, aarch64 and ARMv7-M, which has no 64-bit exclusives).
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace derail::ring {

template <class T, std::size_t N>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>, "slots are copied without constructors");
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");
  static_assert(std::atomic<std::size_t>::is_always_lock_free);

 public:
  static constexpr std::size_t capacity() noexcept { return N; }

  // Producer. False (and counted) when full: the consumer is behind, the sample is dropped.
  bool try_push(const T& value) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == N) {
      full_rejections_.store(full_rejections_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
      return false;
    }
    slots_[head & kMask] = value;
    head_.store(head + 1, std::memory_order_release);  // publishes the slot
    return true;
  }

  // Consumer. False when empty; `out` is untouched then.
  bool try_pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);  // hands the slot back
    return true;
  }

  // Consumer: pops everything and keeps only the newest. False when empty.
  bool pop_latest(T& out) noexcept {
    bool any = false;
    while (try_pop(out)) any = true;
    return any;
  }

  // Either side; a snapshot that may be stale by the time it is used.
  std::size_t size() const noexcept {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  bool empty() const noexcept { return size() == 0; }

  // Pushes refused because the ring was full, since construction (wraps at the word size).
  std::uint64_t full_rejections() const noexcept { return full_rejections_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::size_t kMask = N - 1;
  // 64 = x86-64/aarch64 cache line (the Cortex-M7 has 32): producer and consumer indices on
  // separate lines.
  static constexpr std::size_t kCacheLine = 64;

  // Indices increase without bound (size_t wraps after 2^64 pushes, harmlessly: N divides 2^64).
  alignas(kCacheLine) std::atomic<std::size_t> head_{0};             // written by the producer only
  alignas(kCacheLine) std::atomic<std::size_t> full_rejections_{0};  // producer only
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};             // written by the consumer only
  alignas(kCacheLine) std::array<T, N> slots_{};
};

}  // namespace derail::ring
