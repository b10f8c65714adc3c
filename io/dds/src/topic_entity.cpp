// TopicEntity: topic + reader or writer with explicit QoS and a listener.
#include "derail/dds/detail/topic_entity.hpp"

#include <dds/dds.h>

#include <string>

#include "qos_builder.hpp"

namespace derail::dds::detail {

DdsStatus TopicEntity::open(const Participant& participant, Topic topic, const dds_topic_descriptor_t* descriptor,
                            const TopicQos& qos) {
  close();
  if (!participant.is_open()) return DdsStatus::not_open;
  naming_ = participant.naming();
  const std::string name(topic_name(topic, naming_));
  const dds_entity_t topic_handle = dds_create_topic(participant.handle(), descriptor, name.c_str(), nullptr, nullptr);
  if (topic_handle <= 0) return DdsStatus::topic_create_failed;
  topic_.reset(topic_handle);
  counters_ = kind_->make_counters();
  dds_listener_t* listener = kind_->make_listener(counters_.get());
  const OwnedQos owned(qos);
  const bool reader = kind_->endpoint == EndpointKind::reader;
  const dds_entity_t created = reader ? dds_create_reader(participant.handle(), topic_.get(), owned.get(), listener)
                                      : dds_create_writer(participant.handle(), topic_.get(), owned.get(), listener);
  dds_delete_listener(listener);  // the endpoint keeps its own copy
  if (created <= 0) {
    close();
    return reader ? DdsStatus::reader_create_failed : DdsStatus::writer_create_failed;
  }
  endpoint_.reset(created);
  return DdsStatus::ok;
}

void TopicEntity::close() {
  endpoint_.reset();
  topic_.reset();
}

}  // namespace derail::dds::detail
