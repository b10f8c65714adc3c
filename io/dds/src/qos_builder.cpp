#include "qos_builder.hpp"

namespace derail::dds::detail {

namespace {
// 0 = infinite, as in TopicQos.
dds_duration_t to_duration(std::chrono::nanoseconds d) {
  return d.count() <= 0 ? DDS_INFINITY : static_cast<dds_duration_t>(d.count());
}
}  // namespace

OwnedQos::OwnedQos(const TopicQos& qos) : qos_(dds_create_qos()) {
  dds_qset_reliability(
      qos_, qos.reliability == Reliability::reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
      to_duration(qos.max_blocking));
  dds_qset_durability(
      qos_, qos.durability == Durability::transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, qos.history_depth < 1 ? 1 : qos.history_depth);
  dds_qset_deadline(qos_, to_duration(qos.deadline));
  dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, to_duration(qos.liveliness_lease));
}

OwnedQos::~OwnedQos() { dds_delete_qos(qos_); }

}  // namespace derail::dds::detail
