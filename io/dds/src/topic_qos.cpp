// Per-topic QoS defaults; the table and the reasons are in topic_qos.hpp.
#include "derail/dds/topic_qos.hpp"

namespace derail::dds {

namespace {
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr TopicQos make(Durability durability, std::int32_t depth, std::chrono::nanoseconds deadline) {
  TopicQos qos;
  qos.reliability = Reliability::reliable;
  qos.durability = durability;
  qos.history_depth = depth;
  qos.deadline = deadline;
  qos.liveliness_lease = seconds(1);
  return qos;
}
}  // namespace

TopicQos default_topic_qos(Topic topic) {
  switch (topic) {
    case Topic::track_input: return make(Durability::volatile_kind, 8, milliseconds(100));
    case Topic::derailment_status: return make(Durability::volatile_kind, 4, milliseconds(50));
    case Topic::derailment_alert: return make(Durability::transient_local, 8, seconds(0));
    case Topic::monitor_health: return make(Durability::volatile_kind, 1, seconds(2));
    case Topic::channel_check_a:
    case Topic::channel_check_b: return make(Durability::volatile_kind, 8, milliseconds(50));
  }
  return TopicQos{};
}

}  // namespace derail::dds
