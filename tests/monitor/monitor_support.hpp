#pragma once
// Helpers for the monitor tests: a monitor on the default vehicle, and E2E-correct input frames.
#include <cstdint>

#include "derail/can/message_codec.hpp"
#include "derail/can/messages.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/can_monitor.hpp"

namespace derail::test {

inline monitor::MonitorSettings default_settings() {
  monitor::MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  return s;
}

// Sends VehicleMotion at 100 Hz, TrackGeometry at 20 Hz and TrackPreview at 10 Hz, tick by tick.
struct InputFeeder {
  can::E2eCounter vm, tg, tp;
  double speed_kmh = 300.0;
  double curvature_per_m = 0.0, cant_mm = 0.0;
  double preview_distance_m = 30000.0, preview_curvature_per_m = 0.0, preview_cant_mm = 0.0;
  bool send_speed = true, send_geometry = true, send_preview = true;
  std::uint8_t last_vm_counter = 0;

  void feed(monitor::CanMonitor& m, long tick, std::int64_t now_ns) {
    if (send_speed && tick % 2 == 0) {
      last_vm_counter = vm.next();
      m.receive(can::encode(can::VehicleMotion{speed_kmh, 0.0, true, last_vm_counter}).frame, now_ns);
    }
    if (send_geometry && tick % 10 == 0)
      m.receive(can::encode(can::TrackGeometry{curvature_per_m, cant_mm, true, tg.next()}).frame, now_ns);
    if (send_preview && tick % 20 == 0)
      m.receive(
          can::encode(can::TrackPreview{preview_distance_m, preview_curvature_per_m, preview_cant_mm, tp.next()}).frame,
          now_ns);
  }
};

inline std::int64_t tick_ns(long k) { return 1'000'000'000LL + k * 5'000'000LL; }

}  // namespace derail::test
