// The monitor alone (image_core.hpp): derail-m7, its test images and the board port.
#include <new>

#include "derail/m7/image_core.hpp"
#include "derail/monitor/can_monitor.hpp"

namespace derail::m7 {
namespace {

// Static storage: no heap, the linker counts it in RAM (zeroed storage constructed at start-up:
// as an initialised object it would also take its size in flash, for .data).
alignas(monitor::CanMonitor) unsigned char monitor_storage[sizeof(monitor::CanMonitor)];

}  // namespace

void construct_core(ImageCore which, const monitor::MonitorSettings& settings, const monitor::CurvingMap* map,
                    MonitorStart& out) {
  if (which != ImageCore::alone) {
    out.fault = monitor::MonitorFault::configuration_rejected;
    out.message << "configuration rejected: this image runs the monitor alone (derail-m7-pair runs a pair's channels)";
    return;
  }
  out.core = new (monitor_storage) monitor::CanMonitor(settings, map);
}

}  // namespace derail::m7
