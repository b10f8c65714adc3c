#pragma once
// The type-erased part of Reader<T>: a TopicEntity's reader, its take and its counters. Not for
// direct use.
#include <cstddef>

#include "derail/dds/detail/topic_entity.hpp"
#include "derail/dds/reader_counters.hpp"
#include "derail/dds/take_result.hpp"

namespace derail::dds::detail {

struct ReaderCounts;  // what an open reader counts (reader_entity.cpp)

class ReaderEntity : public CountedEntity<ReaderCounts> {
 public:
  // Non-blocking: takes up to `capacity` samples of `sample_size` bytes into `first`, keeps the
  // valid ones packed at the front. Only the owning (I/O) thread calls this.
  TakeResult take(void* first, std::size_t sample_size, std::size_t capacity);

  ReaderCounters counters() const;
  InputState input_state() const;
};
template <>
const TopicEntity::Kind CountedEntity<ReaderCounts>::kKind;

}  // namespace derail::dds::detail
