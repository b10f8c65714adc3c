#pragma once
// The monitor's own fault, on its health report (MH_Fault). A monitor that refused to start sends
// one health report carrying why, and no status (a microcontroller image has no other way to say it
// to the bus); a running one reports the latched failure of its channel pair or a missed tick
// deadline.
#include <cstdint>
#include <string_view>

namespace derail::monitor {

enum class MonitorFault : std::uint8_t {
  none = 0,
  curving_map_rejected = 1,    // the map is damaged or was built for another vehicle or transition
  configuration_rejected = 2,  // the settings block is damaged or invalid
  channel_disagreement = 3,    // the two channels of a pair disagreed (latched until restart)
  tick_deadline_missed = 4,    // a tick did not complete in time (the board's watchdog saw it)
};

std::string_view to_string(MonitorFault fault);
std::string_view label(MonitorFault fault);

}  // namespace derail::monitor
