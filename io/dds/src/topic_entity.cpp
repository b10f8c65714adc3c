// TopicEntity: topic + reader or writer with explicit QoS and a listener.
#include "derail/dds/detail/topic_entity.hpp"

#include <dds/dds.h>

#include <string>
#include <utility>

#include "qos_builder.hpp"

namespace derail::dds::detail {

TopicEntity::TopicEntity(TopicEntity&& other) noexcept
    : kind_(other.kind_),
      topic_(std::exchange(other.topic_, 0)),
      endpoint_(std::exchange(other.endpoint_, 0)),
      counters_(std::move(other.counters_)) {}

TopicEntity& TopicEntity::operator=(TopicEntity&& other) noexcept {
  if (this != &other) {
    close();
    kind_ = other.kind_;
    topic_ = std::exchange(other.topic_, 0);
    endpoint_ = std::exchange(other.endpoint_, 0);
    counters_ = std::move(other.counters_);
  }
  return *this;
}

DdsStatus TopicEntity::open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                            const TopicQos& qos, MakeListener make_listener, void* owner) {
  close();
  if (!participant.is_open()) return DdsStatus::not_open;
  const std::string name(topic_name(topic));
  topic_ = dds_create_topic(participant.handle(), descriptor, name.c_str(), nullptr, nullptr);
  if (topic_ <= 0) {
    topic_ = 0;
    return DdsStatus::topic_create_failed;
  }
  dds_listener_t* listener = make_listener(owner);
  const OwnedQos owned(qos);
  endpoint_ = kind_ == EndpointKind::reader ? dds_create_reader(participant.handle(), topic_, owned.get(), listener)
                                            : dds_create_writer(participant.handle(), topic_, owned.get(), listener);
  dds_delete_listener(listener);  // the endpoint keeps its own copy
  if (endpoint_ <= 0) {
    endpoint_ = 0;
    close();
    return kind_ == EndpointKind::reader ? DdsStatus::reader_create_failed : DdsStatus::writer_create_failed;
  }
  return DdsStatus::ok;
}

void TopicEntity::close() {
  if (endpoint_ > 0) dds_delete(endpoint_);
  if (topic_ > 0) dds_delete(topic_);
  endpoint_ = 0;
  topic_ = 0;
}

}  // namespace derail::dds::detail
