// Reader: the listener that counts a reader's status events, and a non-blocking take into
// caller memory.
#include "derail/dds/detail/reader_entity.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <atomic>
#include <cstring>

#include "listener_counts.hpp"

namespace derail::dds::detail {

// What an open reader counts: status counts stored by Cyclone's listener threads, then what take
// returned (the I/O thread's own).
struct ReaderCounts {
  std::atomic<std::uint32_t> deadline_missed{0};
  std::atomic<std::uint32_t> writers_lost{0};
  std::atomic<std::uint32_t> writers_alive{0};
  std::atomic<std::uint32_t> writers_matched{0};
  std::atomic<std::uint32_t> incompatible_qos{0};
  std::atomic<std::uint32_t> samples_lost{0};
  std::atomic<std::uint32_t> samples_rejected{0};
  std::uint32_t samples_taken = 0;
  std::uint32_t deadline_missed_at_last_sample = 0;
};

namespace {

// A writer deleted cleanly leaves the match (alive_count drops, not_alive_count does not);
// a writer whose lease expired turns not-alive. Both lower alive_count: that is "lost".
void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
  ReaderCounts& c = *static_cast<ReaderCounts*>(arg);
  if (status.alive_count_change < 0) {
    c.writers_lost.fetch_add(static_cast<std::uint32_t>(-status.alive_count_change), kRelaxed);
  }
  c.writers_alive.store(status.alive_count, kRelaxed);
}

// Samples per dds_take call; the pointer and info arrays live on the stack.
constexpr std::size_t kTakeBatch = 16;
}  // namespace

template <>
const TopicEntity::Kind CountedEntity<ReaderCounts>::kKind{
    EndpointKind::reader, make_owned<ReaderCounts>, [](void* counts) {
      dds_listener_t* listener = dds_create_listener(counts);
      dds_lset_requested_deadline_missed(listener, store_total<&ReaderCounts::deadline_missed>);
      dds_lset_liveliness_changed(listener, on_liveliness_changed);
      dds_lset_subscription_matched(listener, store_current<&ReaderCounts::writers_matched>);
      dds_lset_requested_incompatible_qos(listener, store_total<&ReaderCounts::incompatible_qos>);
      dds_lset_sample_lost(listener, store_total<&ReaderCounts::samples_lost>);
      dds_lset_sample_rejected(listener, store_total<&ReaderCounts::samples_rejected>);
      return listener;
    }};

TakeResult ReaderEntity::take(void* first, std::size_t sample_size, std::size_t capacity) {
  if (!is_open()) return {DdsStatus::not_open, 0};
  auto* out = static_cast<unsigned char*>(first);
  std::size_t count = 0;
  while (count < capacity) {
    const std::size_t batch = std::min(kTakeBatch, capacity - count);
    void* buffers[kTakeBatch];
    dds_sample_info_t infos[kTakeBatch];
    for (std::size_t i = 0; i < batch; ++i) buffers[i] = out + (count + i) * sample_size;
    // Non-null buffers: Cyclone deserialises into our memory, no loan to return.
    const dds_return_t taken = dds_take(endpoint(), buffers, infos, batch, static_cast<std::uint32_t>(batch));
    if (taken < 0) return {DdsStatus::take_failed, count};
    // Keep valid samples packed; invalid ones are dispose/unregister notifications.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(taken); ++i) {
      if (!infos[i].valid_data) continue;
      if (kept != i) std::memcpy(buffers[kept], buffers[i], sample_size);
      ++kept;
    }
    count += kept;
    if (static_cast<std::size_t>(taken) < batch) break;
  }
  if (count > 0) {
    ReaderCounts& c = *counts();
    c.samples_taken += static_cast<std::uint32_t>(count);
    c.deadline_missed_at_last_sample = c.deadline_missed.load(kRelaxed);
  }
  return {DdsStatus::ok, count};
}

ReaderCounters ReaderEntity::counters() const {
  ReaderCounters snapshot;
  const ReaderCounts* c = counts();
  if (c == nullptr) return snapshot;
  snapshot.samples_taken = c->samples_taken;
  snapshot.deadline_missed = c->deadline_missed.load(kRelaxed);
  snapshot.writers_lost = c->writers_lost.load(kRelaxed);
  snapshot.writers_alive = c->writers_alive.load(kRelaxed);
  snapshot.writers_matched = c->writers_matched.load(kRelaxed);
  snapshot.incompatible_qos = c->incompatible_qos.load(kRelaxed);
  snapshot.samples_lost = c->samples_lost.load(kRelaxed);
  snapshot.samples_rejected = c->samples_rejected.load(kRelaxed);
  return snapshot;
}

InputState ReaderEntity::input_state() const {
  const ReaderCounters c = counters();
  const ReaderCounts* mine = counts();
  const std::uint32_t deadline_missed_at_last_sample = mine == nullptr ? 0 : mine->deadline_missed_at_last_sample;
  if (c.writers_alive == 0) {
    return c.writers_matched == 0 && c.incompatible_qos > 0 ? InputState::incompatible_qos : InputState::no_writer;
  }
  if (c.samples_taken == 0) return InputState::waiting_for_first_sample;
  if (c.deadline_missed > deadline_missed_at_last_sample) return InputState::deadline_missed;
  return InputState::ok;
}

}  // namespace derail::dds::detail
