#pragma once
// The type-erased part of Writer<T>: a TopicEntity's writer, its write and its counters. Not for
// direct use.
#include "derail/dds/detail/topic_entity.hpp"
#include "derail/dds/writer_counters.hpp"

namespace derail::dds::detail {

struct WriterCounts;  // what an open writer counts (writer_entity.cpp)

class WriterEntity : public CountedEntity<WriterCounts> {
 public:
  DdsStatus write(const void* sample);
  WriterCounters counters() const;
};
template <>
const TopicEntity::Kind CountedEntity<WriterCounts>::kKind;

}  // namespace derail::dds::detail
