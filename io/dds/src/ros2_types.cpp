// The ROS 2 descriptors, and the checks that the messages' constants number the levels, reasons and
// safe-speed sources as the IDL's enums do (a sample converted either way keeps its meaning).
#include "derail/dds/ros2_types.hpp"

namespace derail::dds {

namespace detail {

dds_topic_descriptor_t renamed_descriptor(const dds_topic_descriptor_t& generated, const char* type_name) {
  dds_topic_descriptor_t out = generated;
  out.m_typename = type_name;
  return out;
}

}  // namespace detail

namespace {

template <class Enum>
constexpr bool same_code(Enum value, int code) {
  return static_cast<int>(value) == code;
}

static_assert(same_code(derail_ALERT_NORMAL, derail_msgs_msg_DerailmentStatus_Constants_LEVEL_NORMAL) &&
              same_code(derail_ALERT_CAUTION, derail_msgs_msg_DerailmentStatus_Constants_LEVEL_CAUTION) &&
              same_code(derail_ALERT_WARNING, derail_msgs_msg_DerailmentStatus_Constants_LEVEL_WARNING) &&
              same_code(derail_ALERT_CRITICAL, derail_msgs_msg_DerailmentStatus_Constants_LEVEL_CRITICAL));
static_assert(same_code(derail_ALERT_NORMAL, derail_msgs_msg_DerailmentAlert_Constants_LEVEL_NORMAL) &&
              same_code(derail_ALERT_CAUTION, derail_msgs_msg_DerailmentAlert_Constants_LEVEL_CAUTION) &&
              same_code(derail_ALERT_WARNING, derail_msgs_msg_DerailmentAlert_Constants_LEVEL_WARNING) &&
              same_code(derail_ALERT_CRITICAL, derail_msgs_msg_DerailmentAlert_Constants_LEVEL_CRITICAL));
static_assert(
    same_code(derail_REASON_DQ_NOW, derail_msgs_msg_DerailmentAlert_Constants_REASON_DQ_NOW) &&
    same_code(derail_REASON_DQ_PREDICTED_AHEAD, derail_msgs_msg_DerailmentAlert_Constants_REASON_DQ_PREDICTED_AHEAD) &&
    same_code(derail_REASON_WHEEL_LIFT, derail_msgs_msg_DerailmentAlert_Constants_REASON_WHEEL_LIFT) &&
    same_code(derail_REASON_INPUTS_LOST, derail_msgs_msg_DerailmentAlert_Constants_REASON_INPUTS_LOST) &&
    same_code(derail_REASON_WHEEL_UNLOADING, derail_msgs_msg_DerailmentAlert_Constants_REASON_WHEEL_UNLOADING) &&
    same_code(derail_REASON_TRACK_SHIFT_FORCE, derail_msgs_msg_DerailmentAlert_Constants_REASON_TRACK_SHIFT_FORCE) &&
    same_code(derail_REASON_MODEL_FAULT, derail_msgs_msg_DerailmentAlert_Constants_REASON_MODEL_FAULT) &&
    same_code(derail_REASON_CHANNEL_DISAGREEMENT,
              derail_msgs_msg_DerailmentAlert_Constants_REASON_CHANNEL_DISAGREEMENT));
static_assert(
    same_code(derail_SAFE_SPEED_CURRENT_SPEED, derail_msgs_msg_DerailmentAlert_Constants_SAFE_SPEED_CURRENT_SPEED) &&
    same_code(derail_SAFE_SPEED_UNDER_TRAIN, derail_msgs_msg_DerailmentAlert_Constants_SAFE_SPEED_UNDER_TRAIN) &&
    same_code(derail_SAFE_SPEED_TRANSITION, derail_msgs_msg_DerailmentAlert_Constants_SAFE_SPEED_TRANSITION) &&
    same_code(derail_SAFE_SPEED_AHEAD, derail_msgs_msg_DerailmentAlert_Constants_SAFE_SPEED_AHEAD));

}  // namespace

// The generated descriptor under its ROS 2 name, made once per type.
template <class Native>
const dds_topic_descriptor_t* renamed_once(const dds_topic_descriptor_t& generated, const char* type_name) {
  static const dds_topic_descriptor_t d = detail::renamed_descriptor(generated, type_name);
  return &d;
}

// rmw_cyclonedds names the DDS type of message pkg/msg/Name "pkg::msg::dds_::Name_".
const dds_topic_descriptor_t* Ros2Of<TrackInput>::descriptor() {
  return renamed_once<TrackInput>(derail_msgs_msg_TrackInput_desc, "derail_msgs::msg::dds_::TrackInput_");
}
const dds_topic_descriptor_t* Ros2Of<DerailmentStatus>::descriptor() {
  return renamed_once<DerailmentStatus>(derail_msgs_msg_DerailmentStatus_desc,
                                        "derail_msgs::msg::dds_::DerailmentStatus_");
}
const dds_topic_descriptor_t* Ros2Of<DerailmentAlert>::descriptor() {
  return renamed_once<DerailmentAlert>(derail_msgs_msg_DerailmentAlert_desc,
                                       "derail_msgs::msg::dds_::DerailmentAlert_");
}
const dds_topic_descriptor_t* Ros2Of<MonitorHealth>::descriptor() {
  return renamed_once<MonitorHealth>(derail_msgs_msg_MonitorHealth_desc, "derail_msgs::msg::dds_::MonitorHealth_");
}
const dds_topic_descriptor_t* Ros2Of<ChannelCheck>::descriptor() {
  return renamed_once<ChannelCheck>(derail_msgs_msg_ChannelCheck_desc, "derail_msgs::msg::dds_::ChannelCheck_");
}

}  // namespace derail::dds
