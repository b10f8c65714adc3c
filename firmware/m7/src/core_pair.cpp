// The monitor alone or one channel of a two-channel pair (image_core.hpp): derail-m7-pair.
#include <new>

#include "derail/m7/image_core.hpp"
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/paired_can_monitor.hpp"

namespace derail::m7 {
namespace {

constexpr std::size_t larger(std::size_t a, std::size_t b) { return a > b ? a : b; }

// One static storage for whichever core runs (no heap; zeroed, constructed at start-up), sized
// for the largest of the three.
constexpr std::size_t kCoreBytes =
    larger(sizeof(monitor::CanMonitor), larger(sizeof(monitor::CanMasterMonitor), sizeof(monitor::CanCheckerMonitor)));
constexpr std::size_t kCoreAlign = larger(
    alignof(monitor::CanMonitor), larger(alignof(monitor::CanMasterMonitor), alignof(monitor::CanCheckerMonitor)));
alignas(kCoreAlign) unsigned char monitor_storage[kCoreBytes];

}  // namespace

void construct_core(ImageCore which, const monitor::MonitorSettings& settings, const monitor::CurvingMap* map,
                    MonitorStart& out) {
  switch (which) {
    case ImageCore::alone: out.core = new (monitor_storage) monitor::CanMonitor(settings, map); return;
    case ImageCore::master: {
      monitor::CanMasterMonitor* m = new (monitor_storage) monitor::CanMasterMonitor(settings, map);
      out.core = m;
      out.paired = m;
      return;
    }
    case ImageCore::checker: {
      monitor::CanCheckerMonitor* c = new (monitor_storage) monitor::CanCheckerMonitor(settings, map);
      out.core = c;
      out.paired = c;
      return;
    }
  }
}

}  // namespace derail::m7
