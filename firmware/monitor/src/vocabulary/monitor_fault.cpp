#include "derail/monitor/monitor_fault.hpp"

#include "names.hpp"

namespace derail::monitor {
namespace {

constexpr std::array<std::string_view, 5> kNames{"none", "curving_map_rejected", "configuration_rejected",
                                                 "channel_disagreement", "tick_deadline_missed"};
// The value table of MH_Fault in io/derail.dbc.
constexpr std::array<std::string_view, 5> kLabels{"none", "curving map rejected", "configuration rejected",
                                                  "channel disagreement", "tick deadline missed"};

}  // namespace

std::string_view to_string(MonitorFault fault) { return names::of(kNames, fault); }
std::string_view label(MonitorFault fault) { return names::of(kLabels, fault); }

}  // namespace derail::monitor
