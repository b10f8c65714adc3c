#pragma once
// The type-erased part of Reader<T>: a TopicEntity's reader + listener counters. Not for
// direct use.
#include <cstddef>
#include <cstdint>

#include "derail/dds/detail/topic_entity.hpp"
#include "derail/dds/reader_counters.hpp"
#include "derail/dds/take_result.hpp"

namespace derail::dds::detail {

struct ReaderListenerCounters;  // atomics updated by Cyclone's listener threads

class ReaderEntity : public TopicEntity {
 public:
  ReaderEntity() : TopicEntity(EndpointKind::reader) {}

  DdsStatus open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                 const TopicQos& qos);

  // Non-blocking: takes up to `capacity` samples of `sample_size` bytes into `first`, keeps the
  // valid ones packed at the front. Only the owning (I/O) thread calls this.
  TakeResult take(void* first, std::size_t sample_size, std::size_t capacity);

  ReaderCounters counters() const;
  InputState input_state() const;

 private:
  static ::dds_listener* make_listener(void* self);

  std::uint32_t samples_taken_ = 0;
  std::uint32_t deadline_missed_at_last_sample_ = 0;
};

}  // namespace derail::dds::detail
