// Writes a long recorded input log as the vehicle's bus carries it: VehicleMotion at 100 Hz,
// TrackGeometry at 20 Hz and TrackPreview at 10 Hz, E2E-correct, a route of straights and curves
// (R 3000 m / 100 mm, R 1500 m / 150 mm, R 6000 m / 60 mm) repeated at 200 km/h. Streamed: memory
// does not depend on the length. For the replay's memory and speed over hours of driving.
//   make_long_log HOURS OUTPUT.log
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "derail/can/message_codec.hpp"
#include "derail/can/messages.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/candump/log_writer.hpp"

using namespace derail;

namespace {

struct Segment {
  double length_m;
  double radius_m;  // 0 straight
  double cant_mm;
};
constexpr Segment kRoute[] = {{6000.0, 0.0, 0.0},      {2500.0, 3000.0, 100.0}, {4000.0, 0.0, 0.0},
                              {1800.0, 1500.0, 150.0}, {5000.0, 0.0, 0.0},      {3000.0, 6000.0, 60.0}};
constexpr double kRouteLength_m = 6000.0 + 2500.0 + 4000.0 + 1800.0 + 5000.0 + 3000.0;

// The segment at distance s along the repeated route, and the distance to the next one.
const Segment& segment_at(double s, double& to_next_m, const Segment*& next) {
  double start = std::floor(s / kRouteLength_m) * kRouteLength_m;
  for (std::size_t i = 0;; i = (i + 1) % std::size(kRoute)) {
    if (s < start + kRoute[i].length_m) {
      to_next_m = start + kRoute[i].length_m - s;
      next = &kRoute[(i + 1) % std::size(kRoute)];
      return kRoute[i];
    }
    start += kRoute[i].length_m;
  }
}

double curvature(const Segment& g) { return g.radius_m == 0.0 ? 0.0 : 1.0 / g.radius_m; }

}  // namespace

int main(int argc, char** argv) {
  char* end = nullptr;
  const double hours = argc == 3 ? std::strtod(argv[1], &end) : 0.0;
  if (argc != 3 || end == argv[1] || *end != '\0' || !(hours > 0.0 && hours <= 48.0)) {
    std::fprintf(stderr, "usage: make_long_log HOURS OUTPUT.log   (0 < HOURS <= 48)\n");
    return 2;
  }
  candump::StreamingWriteOptions wo;
  wo.flush_every_frames = 4096;
  candump::StreamingLogWriter::OpenResult opened = candump::StreamingLogWriter::open(argv[2], wo);
  if (!opened.ok()) {
    std::fprintf(stderr, "make_long_log: %s\n", opened.error.c_str());
    return 1;
  }
  candump::StreamingLogWriter& w = *opened.writer;
  candump::InterfaceName iface;
  iface.assign("can0");
  can::E2eCounter vm, tg, tp;
  constexpr double kSpeed_kmh = 200.0;
  const std::int64_t t0 = 1'700'000'000'000'000'000;  // an arbitrary wall-clock start
  const long steps = std::lround(hours * 3600.0 * 100.0);
  bool ok = true;
  for (long k = 0; k <= steps && ok; ++k) {  // 10 ms steps
    const double s = kSpeed_kmh / 3.6 * static_cast<double>(k) * 0.01;
    const std::int64_t t_ns = t0 + static_cast<std::int64_t>(k) * 10'000'000 + 137'000;  // not on tick edges
    ok = w.write(candump::from_can_frame(can::encode(can::VehicleMotion{kSpeed_kmh, 0.0, true, vm.next()}).frame, t_ns,
                                         iface))
             .ok();
    if (k % 5 == 0) {
      double to_next = 0.0;
      const Segment* next = nullptr;
      const Segment& here = segment_at(s, to_next, next);
      const can::TrackGeometry g{curvature(here), here.cant_mm, true, tg.next()};
      ok = ok && w.write(candump::from_can_frame(can::encode(g).frame, t_ns + 1'000'000, iface)).ok();
      if (k % 10 == 0) {
        const can::TrackPreview p{to_next, curvature(*next), next->cant_mm, tp.next()};
        ok = ok && w.write(candump::from_can_frame(can::encode(p).frame, t_ns + 2'000'000, iface)).ok();
      }
    }
  }
  const candump::WriteResult closed = w.close();
  if (!ok || !closed.ok()) {
    std::fprintf(stderr, "make_long_log: %s: %s\n", argv[2], closed.error.c_str());
    return 1;
  }
  std::printf("make_long_log: %s: %.1f h, %zu frames\n", argv[2], hours, w.frames_written());
  return 0;
}
