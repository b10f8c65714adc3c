// Reader: the listener that counts a reader's status events, and a non-blocking take into
// caller memory.
#include "derail/dds/detail/reader_entity.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <atomic>
#include <cstring>

namespace derail::dds::detail {

// Written by Cyclone's listener threads, read by the I/O thread: atomics, relaxed is enough
// (each counter is independent; no data is published through them).
struct ReaderListenerCounters {
  std::atomic<std::uint32_t> deadline_missed{0};
  std::atomic<std::uint32_t> writers_lost{0};
  std::atomic<std::uint32_t> writers_alive{0};
  std::atomic<std::uint32_t> writers_matched{0};
  std::atomic<std::uint32_t> incompatible_qos{0};
  std::atomic<std::uint32_t> samples_lost{0};
  std::atomic<std::uint32_t> samples_rejected{0};
};

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;

ReaderListenerCounters& counters_of(void* arg) { return *static_cast<ReaderListenerCounters*>(arg); }

void on_deadline_missed(dds_entity_t, const dds_requested_deadline_missed_status_t status, void* arg) {
  counters_of(arg).deadline_missed.store(status.total_count, kRelaxed);
}

// A writer deleted cleanly leaves the match (alive_count drops, not_alive_count does not);
// a writer whose lease expired turns not-alive. Both lower alive_count: that is "lost".
void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
  ReaderListenerCounters& c = counters_of(arg);
  if (status.alive_count_change < 0) {
    c.writers_lost.fetch_add(static_cast<std::uint32_t>(-status.alive_count_change), kRelaxed);
  }
  c.writers_alive.store(status.alive_count, kRelaxed);
}

void on_subscription_matched(dds_entity_t, const dds_subscription_matched_status_t status, void* arg) {
  counters_of(arg).writers_matched.store(status.current_count, kRelaxed);
}

void on_incompatible_qos(dds_entity_t, const dds_requested_incompatible_qos_status_t status, void* arg) {
  counters_of(arg).incompatible_qos.store(status.total_count, kRelaxed);
}

void on_sample_lost(dds_entity_t, const dds_sample_lost_status_t status, void* arg) {
  counters_of(arg).samples_lost.store(status.total_count, kRelaxed);
}

void on_sample_rejected(dds_entity_t, const dds_sample_rejected_status_t status, void* arg) {
  counters_of(arg).samples_rejected.store(status.total_count, kRelaxed);
}

// Samples per dds_take call; the pointer and info arrays live on the stack.
constexpr std::size_t kTakeBatch = 16;
}  // namespace

DdsStatus ReaderEntity::open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                             const TopicQos& qos) {
  return TopicEntity::open(participant, topic, descriptor, qos, make_listener, this);
}

dds_listener_t* ReaderEntity::make_listener(void* self) {
  ReaderEntity& entity = *static_cast<ReaderEntity*>(self);
  entity.samples_taken_ = 0;
  entity.deadline_missed_at_last_sample_ = 0;
  dds_listener_t* listener = dds_create_listener(&entity.make_counters<ReaderListenerCounters>());
  dds_lset_requested_deadline_missed(listener, on_deadline_missed);
  dds_lset_liveliness_changed(listener, on_liveliness_changed);
  dds_lset_subscription_matched(listener, on_subscription_matched);
  dds_lset_requested_incompatible_qos(listener, on_incompatible_qos);
  dds_lset_sample_lost(listener, on_sample_lost);
  dds_lset_sample_rejected(listener, on_sample_rejected);
  return listener;
}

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
    samples_taken_ += static_cast<std::uint32_t>(count);
    deadline_missed_at_last_sample_ = counters_as<ReaderListenerCounters>()->deadline_missed.load(kRelaxed);
  }
  return {DdsStatus::ok, count};
}

ReaderCounters ReaderEntity::counters() const {
  ReaderCounters snapshot;
  snapshot.samples_taken = samples_taken_;
  const ReaderListenerCounters* listened = counters_as<ReaderListenerCounters>();
  if (listened == nullptr) return snapshot;
  snapshot.deadline_missed = listened->deadline_missed.load(kRelaxed);
  snapshot.writers_lost = listened->writers_lost.load(kRelaxed);
  snapshot.writers_alive = listened->writers_alive.load(kRelaxed);
  snapshot.writers_matched = listened->writers_matched.load(kRelaxed);
  snapshot.incompatible_qos = listened->incompatible_qos.load(kRelaxed);
  snapshot.samples_lost = listened->samples_lost.load(kRelaxed);
  snapshot.samples_rejected = listened->samples_rejected.load(kRelaxed);
  return snapshot;
}

InputState ReaderEntity::input_state() const {
  const ReaderCounters c = counters();
  if (c.writers_alive == 0) {
    return c.writers_matched == 0 && c.incompatible_qos > 0 ? InputState::incompatible_qos : InputState::no_writer;
  }
  if (c.samples_taken == 0) return InputState::waiting_for_first_sample;
  if (c.deadline_missed > deadline_missed_at_last_sample_) return InputState::deadline_missed;
  return InputState::ok;
}

}  // namespace derail::dds::detail
