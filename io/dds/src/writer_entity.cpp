// Writer: the listener that counts a writer's status events, and the write.
#include "derail/dds/detail/writer_entity.hpp"

#include <dds/dds.h>

#include <atomic>

#include "listener_counts.hpp"

namespace derail::dds::detail {

// What an open writer counts: status counts stored by Cyclone's listener threads, then its writes
// (the I/O thread's own).
struct WriterCounts {
  std::atomic<std::uint32_t> deadline_missed{0};
  std::atomic<std::uint32_t> readers_matched{0};
  std::atomic<std::uint32_t> incompatible_qos{0};
  std::uint32_t samples_written = 0;
  std::uint32_t write_failures = 0;
};

template <>
const TopicEntity::Kind CountedEntity<WriterCounts>::kKind{
    EndpointKind::writer, make_owned<WriterCounts>, [](void* counts) {
      dds_listener_t* listener = dds_create_listener(counts);
      dds_lset_offered_deadline_missed(listener, store_total<&WriterCounts::deadline_missed>);
      dds_lset_publication_matched(listener, store_current<&WriterCounts::readers_matched>);
      dds_lset_offered_incompatible_qos(listener, store_total<&WriterCounts::incompatible_qos>);
      return listener;
    }};

DdsStatus WriterEntity::write(const void* sample) {
  if (!is_open()) return DdsStatus::not_open;
  WriterCounts& c = *counts();
  if (dds_write(endpoint(), sample) != DDS_RETCODE_OK) {
    ++c.write_failures;
    return DdsStatus::write_failed;
  }
  ++c.samples_written;
  return DdsStatus::ok;
}

WriterCounters WriterEntity::counters() const {
  WriterCounters snapshot;
  const WriterCounts* c = counts();
  if (c == nullptr) return snapshot;
  snapshot.samples_written = c->samples_written;
  snapshot.write_failures = c->write_failures;
  snapshot.deadline_missed = c->deadline_missed.load(kRelaxed);
  snapshot.readers_matched = c->readers_matched.load(kRelaxed);
  snapshot.incompatible_qos = c->incompatible_qos.load(kRelaxed);
  return snapshot;
}

}  // namespace derail::dds::detail
