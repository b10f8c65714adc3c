#pragma once
// What ReaderEntity and WriterEntity share: a topic and one endpoint on it (a reader or a
// writer), created with explicit QoS and a listener, deleted on close. Not for direct use.
#include <cstdint>
#include <memory>

#include "derail/dds/dds_status.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/topic_qos.hpp"
#include "derail/dds/topic_types.hpp"

struct dds_listener;  // Cyclone's dds_listener_t, kept out of the public headers

namespace derail::dds::detail {

enum class EndpointKind : std::uint8_t { reader, writer };

class TopicEntity {
 public:
  explicit TopicEntity(EndpointKind kind) : kind_(kind) {}
  ~TopicEntity() { close(); }
  TopicEntity(const TopicEntity&) = delete;
  TopicEntity& operator=(const TopicEntity&) = delete;
  TopicEntity(TopicEntity&& other) noexcept;
  TopicEntity& operator=(TopicEntity&& other) noexcept;

  // dds_delete waits for listener calls in progress: after close no callback runs.
  void close();
  bool is_open() const { return endpoint_ > 0; }

 protected:
  // Called once the topic exists: makes fresh counters at `owner` and the listener that updates
  // them (set at creation so that no early match or liveliness event is missed).
  using MakeListener = ::dds_listener* (*)(void* owner);

  DdsStatus open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                 const TopicQos& qos, MakeListener make_listener, void* owner);
  std::int32_t endpoint() const { return endpoint_; }  // dds_entity_t

  // Fresh counters for the listener (Cyclone's threads update them), owned here: close() runs
  // before they are freed, and dds_delete waits for listener calls in progress.
  template <class Counters>
  Counters& make_counters() {
    counters_ = Owned(new Counters(), [](void* p) { delete static_cast<Counters*>(p); });
    return *static_cast<Counters*>(counters_.get());
  }
  // Null before the first open.
  template <class Counters>
  const Counters* counters_as() const {
    return static_cast<const Counters*>(counters_.get());
  }

 private:
  using Owned = std::unique_ptr<void, void (*)(void*)>;

  EndpointKind kind_;
  std::int32_t topic_ = 0;            // dds_entity_t
  std::int32_t endpoint_ = 0;         // dds_entity_t: the reader or the writer
  Owned counters_{nullptr, nullptr};  // stable address for the listener
};

// The typed face Reader<T> and Writer<T> share: T's topic, its default QoS, open/close, counters.
template <class T, class Entity>
class TypedEntity {
 public:
  DdsStatus open(const Participant& participant, const TopicQos& qos = default_topic_qos(TopicOf<T>::topic)) {
    return entity_.open(participant, TopicOf<T>::topic, TopicOf<T>::descriptor(), qos);
  }
  void close() { entity_.close(); }
  bool is_open() const { return entity_.is_open(); }
  auto counters() const { return entity_.counters(); }

 protected:
  Entity entity_;
};

}  // namespace derail::dds::detail
