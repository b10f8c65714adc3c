/* Gives derail_dds_types a source of its own; the generated derail.c comes in through
 * derail_idl's INTERFACE_SOURCES, the ROS 2 names' through derail_ros2_idl's. */
#include "derail.h"
