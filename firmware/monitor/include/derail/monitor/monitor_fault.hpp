#pragma once
// Why a monitor refused to start. It then sends one health report carrying the fault and no status
// (a microcontroller image has no other way to say it to the bus).
#include <cstdint>
#include <string_view>

namespace derail::monitor {

enum class MonitorFault : std::uint8_t {
  none = 0,
  curving_map_rejected = 1,    // the map is damaged or was built for another vehicle or transition
  configuration_rejected = 2,  // the settings block is damaged or invalid
};

std::string_view to_string(MonitorFault fault);
std::string_view label(MonitorFault fault);

}  // namespace derail::monitor
