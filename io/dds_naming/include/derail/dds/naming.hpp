#pragma once
// Which names the derail topics and types travel under on DDS: the project's own (topic
// "derail_status", type "derail::DerailmentStatus", io/idl/derail.idl) or ROS 2's (topic
// "rt/derail/status", type "derail_msgs::msg::dds_::DerailmentStatus_", io/ros2/derail_msgs), so
// that ROS 2 tools on a machine with the derail_msgs package see the monitor's topics. Peers talk
// only when they use the same naming: the topics differ.
#include <cstdint>
#include <optional>
#include <string_view>

namespace derail::dds {

enum class Naming : std::uint8_t { native, ros2 };

// "native" / "ros2", as [interfaces] dds_naming writes them.
std::string_view to_string(Naming naming);
std::optional<Naming> parse_naming(std::string_view text);

}  // namespace derail::dds
