#pragma once
// The monitor's storage and its construction, one file per image: src/core_alone.cpp (the monitor
// alone: derail-m7, its test images, the board port) or src/core_pair.cpp (also the two channels of
// a pair: derail-m7-pair). An image links one of them, so that the pair's cores and their queues
// take RAM only in the image that runs them.
#include "derail/m7/monitor_start.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::m7 {

// Constructs the core `which` names (start_monitor calls it once). One the image does not hold
// leaves out.core null with a configuration fault and its reason in out.message.
void construct_core(ImageCore which, const monitor::MonitorSettings& settings, const monitor::CurvingMap* map,
                    MonitorStart& out);

}  // namespace derail::m7
