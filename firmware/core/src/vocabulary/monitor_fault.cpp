#include "derail/monitor/monitor_fault.hpp"

namespace derail::monitor {

std::string_view to_string(MonitorFault fault) {
  switch (fault) {
    case MonitorFault::none: return "none";
    case MonitorFault::curving_map_rejected: return "curving_map_rejected";
    case MonitorFault::configuration_rejected: return "configuration_rejected";
  }
  return "invalid";
}

std::string_view label(MonitorFault fault) {
  switch (fault) {
    case MonitorFault::none: return "none";
    case MonitorFault::curving_map_rejected: return "curving map rejected";
    case MonitorFault::configuration_rejected: return "configuration rejected";
  }
  return "invalid";
}

}  // namespace derail::monitor
