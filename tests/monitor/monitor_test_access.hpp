#pragma once
// The monitor's test hook (test builds only): a test links derail_monitor_test_hooks, the tick
// compiled with DERAIL_MONITOR_TEST_HOOKS, and forces a model reset with it. Linked against the
// product's derail_monitor_core alone the request is never read (hook_is_compiled_in() tells).
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/monitor.hpp"

namespace derail::monitor {

struct MonitorTestAccess {
  // The next tick resets the model, as a state out of bounds would (Vehicle::reset).
  static void force_model_reset(Monitor& m) { m.forced_reset_ = true; }
  // Whether the tick read the last request (false: this binary has the product's tick).
  static bool request_pending(const Monitor& m) { return m.forced_reset_; }
  static void force_model_reset(CanMonitor& m) { force_model_reset(m.monitor()); }
  static bool request_pending(const CanMonitor& m) { return request_pending(m.monitor()); }
  // The model itself, to corrupt its state as a random hardware fault would (the channel tests).
  static model::Vehicle& vehicle(Monitor& m) { return m.vehicle_; }
};

}  // namespace derail::monitor
