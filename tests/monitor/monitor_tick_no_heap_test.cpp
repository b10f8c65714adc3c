// A whole tick (decode, model, Y/Q processing, alerts, prediction, encode) allocates nothing.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "derail/monitor/curving_map.hpp"
#include "monitor_support.hpp"
#include "support/alloc_guard.hpp"
#include "support/builtin_map.hpp"

using namespace derail;
using namespace derail::monitor;

TEST(MonitorTickNoHeap, GuardCatchesAnAllocation) {
  test::AllocGuard guard;
  auto v = std::make_unique<std::vector<int>>(3);
  EXPECT_GE(guard.allocations(), 1u);
}

TEST(MonitorTickNoHeap, TicksAllocateNothing) {
  const CurvingMap& map = test::builtin_curving_map();
  auto m = std::make_unique<CanMonitor>(test::default_settings(), &map);
  test::InputFeeder in;
  in.preview_distance_m = 500.0;
  in.preview_curvature_per_m = 1.0 / 1500.0;
  in.preview_cant_mm = 100.0;
  TickFrames out;
  std::uint16_t flags = 0;
  {
    test::AllocGuard guard;
    for (long k = 0; k < 2000; ++k) {
      if (k == 300) {
        in.curvature_per_m = 1.0 / 1500.0;  // into the curve
        in.cant_mm = 100.0;
      }
      if (k == 1500) in.send_speed = false;  // and inputs lost
      in.feed(*m, k, test::tick_ns(k));
      can::CanFrame bad = can::encode(can::TrackGeometry{0.0, 0.0, true, 3}).frame;
      bad.data[0] ^= 1;
      m->receive(bad, test::tick_ns(k));
      flags |= m->tick(test::tick_ns(k), out).flags;
    }
    EXPECT_EQ(guard.allocations(), 0u);
  }
  EXPECT_NE(flags & monitor::status_flag::frames_rejected_last_second, 0);
  EXPECT_NE(flags & monitor::status_flag::speed_input_stale, 0);
}
