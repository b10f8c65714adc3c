// Writes the recorded input logs of the replay golden tests (tests/golden/replay/*.in.log): a
// vehicle running a route at a constant speed, with VehicleMotion at 100 Hz, TrackGeometry at 20 Hz
// and TrackPreview at 10 Hz, E2E-correct; a scenario with track quality classes also sends
// TrackQuality at 1 Hz and at every change. Run once; the logs are committed as the recordings.
//   make_replay_inputs OUTPUT_DIR
#include <cstdio>
#include <string>
#include <vector>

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

// From `from_s` on, the train's bus names this track quality class (TrackQuality).
struct QualityFrom {
  double from_s;
  std::uint8_t quality_class;
};

struct Scenario {
  std::string name;
  double speed_kmh;
  double seconds;
  std::vector<Segment> route;
  std::vector<QualityFrom> quality{};  // none: no TrackQuality sent (the configured class holds)
};

// The class named at time t, or nullptr before the first.
const QualityFrom* quality_at(const Scenario& sc, double t) {
  const QualityFrom* q = nullptr;
  for (const QualityFrom& x : sc.quality)
    if (x.from_s <= t + 1e-9) q = &x;
  return q;
}

// The segment at distance s, and the distance to the start of the next one.
const Segment& segment_at(const Scenario& sc, double s, double& to_next_m, const Segment*& next) {
  double start = 0.0;
  for (std::size_t i = 0; i < sc.route.size(); ++i) {
    if (s < start + sc.route[i].length_m || i + 1 == sc.route.size()) {
      to_next_m = start + sc.route[i].length_m - s;
      next = i + 1 < sc.route.size() ? &sc.route[i + 1] : &sc.route[i];
      return sc.route[i];
    }
    start += sc.route[i].length_m;
  }
  return sc.route.back();
}

std::vector<candump::LoggedFrame> record(const Scenario& sc) {
  candump::InterfaceName iface;
  iface.assign("can0");
  std::vector<candump::LoggedFrame> frames;
  can::E2eCounter vm, tg, tp, tq;
  const QualityFrom* last_quality = nullptr;
  const std::int64_t t0 = 1'700'000'000'000'000'000;  // an arbitrary wall-clock start
  const double v = sc.speed_kmh / 3.6;
  for (int k = 0; k * 0.01 <= sc.seconds; ++k) {  // 10 ms steps
    const double t = k * 0.01;
    const double s = v * t;
    const std::int64_t t_ns = t0 + static_cast<std::int64_t>(k) * 10'000'000 + 137'000;  // not on tick edges
    can::VehicleMotion m{sc.speed_kmh, 0.0, true, vm.next()};
    frames.push_back(candump::from_can_frame(can::encode(m).frame, t_ns, iface));
    if (k % 5 == 0) {
      double to_next = 0.0;
      const Segment* next = nullptr;
      const Segment& here = segment_at(sc, s, to_next, next);
      can::TrackGeometry g{here.radius_m == 0.0 ? 0.0 : 1.0 / here.radius_m, here.cant_mm, true, tg.next()};
      frames.push_back(candump::from_can_frame(can::encode(g).frame, t_ns + 1'000'000, iface));
      if (k % 10 == 0) {
        can::TrackPreview p{to_next < 32000.0 ? to_next : 32000.0, next->radius_m == 0.0 ? 0.0 : 1.0 / next->radius_m,
                            next->cant_mm, tp.next()};
        frames.push_back(candump::from_can_frame(can::encode(p).frame, t_ns + 2'000'000, iface));
      }
    }
    // TrackQuality: on every change of class, and repeated every second.
    const QualityFrom* q = quality_at(sc, t);
    if (q != nullptr && (q != last_quality || k % 100 == 0)) {
      const can::TrackQuality tq_frame{q->quality_class, tq.next()};
      frames.push_back(candump::from_can_frame(can::encode(tq_frame).frame, t_ns + 3'000'000, iface));
      last_quality = q;
    }
  }
  return frames;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_replay_inputs OUTPUT_DIR\n");
    return 2;
  }
  const std::vector<Scenario> scenarios{
      {"straight_cruise_300", 300.0, 20.0, {{100000.0, 0.0, 0.0}}},
      {"curve_within_limits_250", 250.0, 40.0, {{1000.0, 0.0, 0.0}, {3000.0, 4000.0, 150.0}, {100000.0, 0.0, 0.0}}},
      {"overspeed_into_curve_300", 300.0, 40.0, {{1500.0, 0.0, 0.0}, {3000.0, 1500.0, 150.0}, {100000.0, 0.0, 0.0}}},
      // The same curve at the safe speed the monitor recommends in the overspeed run (DA_SafeSpeedKmh
      // for the default track quality class, german-low; 232.8 km/h on ideal track).
      {"safe_speed_into_curve_german_low",
       197.0,
       45.0,
       {{1500.0, 0.0, 0.0}, {3000.0, 1500.0, 150.0}, {100000.0, 0.0, 0.0}}},
      // R 1500 m / 150 mm at 180 km/h with the section's class on the bus: german-low from the
      // start, german-high from 25 s on (1250 m, every wheelset in the curve, the same curve
      // previewed ahead): the advisory drops from german-low's safe speed to german-high's at
      // that tick.
      {"quality_switch_curve_180", 180.0, 40.0, {{500.0, 0.0, 0.0}, {100000.0, 1500.0, 150.0}}, {{0.0, 1}, {25.0, 2}}},
  };
  for (const Scenario& sc : scenarios) {
    const std::string path = std::string(argv[1]) + "/" + sc.name + ".in.log";
    const auto w = candump::write_log_atomically(path, record(sc));
    if (!w.ok()) {
      std::fprintf(stderr, "%s\n", w.error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", path.c_str());
  }
  return 0;
}
