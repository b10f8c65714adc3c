#pragma once
// The type-erased part of Writer<T>: a TopicEntity's writer + listener counters. Not for
// direct use.
#include <cstdint>

#include "derail/dds/detail/topic_entity.hpp"
#include "derail/dds/writer_counters.hpp"

namespace derail::dds::detail {

struct WriterListenerCounters;  // atomics updated by Cyclone's listener threads

class WriterEntity : public TopicEntity {
 public:
  WriterEntity() : TopicEntity(EndpointKind::writer) {}

  DdsStatus open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                 const TopicQos& qos);

  DdsStatus write(const void* sample);
  WriterCounters counters() const;

 private:
  static ::dds_listener* make_listener(void* self);

  std::uint32_t samples_written_ = 0;
  std::uint32_t write_failures_ = 0;
};

}  // namespace derail::dds::detail
