// Writer: the listener that counts a writer's status events, and the write.
#include "derail/dds/detail/writer_entity.hpp"

#include <dds/dds.h>

#include <atomic>

namespace derail::dds::detail {

struct WriterListenerCounters {
  std::atomic<std::uint32_t> deadline_missed{0};
  std::atomic<std::uint32_t> readers_matched{0};
  std::atomic<std::uint32_t> incompatible_qos{0};
};

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;

WriterListenerCounters& counters_of(void* arg) { return *static_cast<WriterListenerCounters*>(arg); }

void on_deadline_missed(dds_entity_t, const dds_offered_deadline_missed_status_t status, void* arg) {
  counters_of(arg).deadline_missed.store(status.total_count, kRelaxed);
}

void on_publication_matched(dds_entity_t, const dds_publication_matched_status_t status, void* arg) {
  counters_of(arg).readers_matched.store(status.current_count, kRelaxed);
}

void on_incompatible_qos(dds_entity_t, const dds_offered_incompatible_qos_status_t status, void* arg) {
  counters_of(arg).incompatible_qos.store(status.total_count, kRelaxed);
}
}  // namespace

DdsStatus WriterEntity::open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                             const TopicQos& qos) {
  return TopicEntity::open(participant, topic, descriptor, qos, make_listener, this);
}

dds_listener_t* WriterEntity::make_listener(void* self) {
  WriterEntity& entity = *static_cast<WriterEntity*>(self);
  entity.samples_written_ = 0;
  entity.write_failures_ = 0;
  dds_listener_t* listener = dds_create_listener(&entity.make_counters<WriterListenerCounters>());
  dds_lset_offered_deadline_missed(listener, on_deadline_missed);
  dds_lset_publication_matched(listener, on_publication_matched);
  dds_lset_offered_incompatible_qos(listener, on_incompatible_qos);
  return listener;
}

DdsStatus WriterEntity::write(const void* sample) {
  if (!is_open()) return DdsStatus::not_open;
  if (dds_write(endpoint(), sample) != DDS_RETCODE_OK) {
    ++write_failures_;
    return DdsStatus::write_failed;
  }
  ++samples_written_;
  return DdsStatus::ok;
}

WriterCounters WriterEntity::counters() const {
  WriterCounters snapshot;
  snapshot.samples_written = samples_written_;
  snapshot.write_failures = write_failures_;
  const WriterListenerCounters* listened = counters_as<WriterListenerCounters>();
  if (listened == nullptr) return snapshot;
  snapshot.deadline_missed = listened->deadline_missed.load(kRelaxed);
  snapshot.readers_matched = listened->readers_matched.load(kRelaxed);
  snapshot.incompatible_qos = listened->incompatible_qos.load(kRelaxed);
  return snapshot;
}

}  // namespace derail::dds::detail
