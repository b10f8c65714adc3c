# derail_msgs: built in a ROS 2 workspace (colcon build), not by the derail build, which uses the
# IDL these messages translate to (io/ros2/idl, checked by scripts/ros2-idl.sh --check).
cmake_minimum_required(VERSION 3.16)
project(derail_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  msg/TrackInput.msg
  msg/DerailmentStatus.msg
  msg/DerailmentAlert.msg
  msg/MonitorHealth.msg
  msg/ChannelCheck.msg
)

ament_package()
