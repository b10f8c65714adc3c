#pragma once
// What ReaderEntity and WriterEntity share: a topic and one endpoint on it (a reader or a
// writer), created with explicit QoS and a listener, deleted on close. Not for direct use.
#include <cstdint>
#include <memory>

#include "derail/dds/dds_status.hpp"
#include "derail/dds/detail/unique_entity.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/ros2_types.hpp"
#include "derail/dds/topic_qos.hpp"
#include "derail/dds/topic_types.hpp"

struct dds_listener;  // Cyclone's dds_listener_t, kept out of the public headers

namespace derail::dds::detail {

enum class EndpointKind : std::uint8_t { reader, writer };

class TopicEntity {
 public:
  // The topic, then the endpoint with explicit QoS and, from its first event on, the listener
  // (so that no early match or liveliness event is missed) updating fresh counters. The topic's
  // name is the one of the participant's naming; `descriptor` must be of that naming too.
  DdsStatus open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                 const TopicQos& qos);
  // dds_delete waits for listener calls in progress: after close no callback runs.
  void close();
  bool is_open() const { return endpoint_.held(); }
  Naming naming() const { return naming_; }  // of the last open

  // The endpoint is deleted before the counters its listener updates are freed: here by close(),
  // in a move by the order of the members.
  ~TopicEntity() { close(); }
  TopicEntity(TopicEntity&&) noexcept = default;
  TopicEntity& operator=(TopicEntity&&) noexcept = default;

 protected:
  using Owned = std::unique_ptr<void, void (*)(void*)>;
  // What a reader and a writer do differently at open.
  struct Kind {
    EndpointKind endpoint;
    Owned (*make_counters)();                          // fresh at every open: counts start from 0
    ::dds_listener* (*make_listener)(void* counters);  // the listener that updates them
  };
  template <class Counters>
  static Owned make_owned() {
    return Owned(new Counters(), [](void* p) { delete static_cast<Counters*>(p); });
  }

  explicit TopicEntity(const Kind& kind) : kind_(&kind) {}
  std::int32_t endpoint() const { return endpoint_.get(); }  // dds_entity_t
  void* counters() const { return counters_.get(); }         // null before the first open; kept after close

 private:
  const Kind* kind_;
  Naming naming_ = Naming::native;
  UniqueEntity endpoint_;             // the reader or the writer
  UniqueEntity topic_;                // after the endpoint: deleted after it
  Owned counters_{nullptr, nullptr};  // last: freed after both; a stable address for the listener
};

// A TopicEntity of one kind: Counts, what the kind counts, and its Kind (how it opens) are
// defined in the kind's .cpp, the Kind declared beside the class that derives from this.
template <class Counts>
class CountedEntity : public TopicEntity {
 protected:
  CountedEntity() : TopicEntity(kKind) {}
  // Null before the first open; kept after close.
  Counts* counts() { return static_cast<Counts*>(counters()); }
  const Counts* counts() const { return static_cast<const Counts*>(counters()); }

 private:
  static const Kind kKind;
};

// The typed face Reader<T> and Writer<T> share: T's topic, its default QoS, open/close, counters.
// Under ROS 2 names the endpoint carries Ros2Of<T>::Type; Reader<T> and Writer<T> convert.
template <class T, class Entity>
class TypedEntity {
 public:
  DdsStatus open(const Participant& participant, const TopicQos& qos = default_topic_qos(TopicOf<T>::topic)) {
    return entity_.open(participant, TopicOf<T>::topic, descriptor_of<T>(participant.naming()), qos);
  }
  // On one of T's topics (TopicOf<T>::topics, e.g. Topic::channel_check_b); another: topic_create_failed.
  DdsStatus open(const Participant& participant, Topic topic) {
    return open(participant, topic, default_topic_qos(topic));
  }
  DdsStatus open(const Participant& participant, Topic topic, const TopicQos& qos) {
    if (!TopicOf<T>::travels_on(topic)) return DdsStatus::topic_create_failed;
    return entity_.open(participant, topic, descriptor_of<T>(participant.naming()), qos);
  }
  void close() { entity_.close(); }
  bool is_open() const { return entity_.is_open(); }
  auto counters() const { return entity_.counters(); }

 protected:
  Entity entity_;
};

}  // namespace derail::dds::detail
