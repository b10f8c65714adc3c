// The loop body every port runs (MonitorLoop: clock, inputs, tick, outputs) allocates nothing: 4000
// ticks in virtual time with a primary input that goes silent and a fallback that takes over, a
// sink that counts, all inside an allocation guard. The sink sees every tick's frames.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <vector>

#include "derail/can/message_codec.hpp"
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/monitor_loop.hpp"
#include "monitor_support.hpp"
#include "support/alloc_guard.hpp"
#include "support/builtin_map.hpp"

using namespace derail;
using namespace derail::monitor;

namespace {

// Speed at 100 Hz and geometry at 20 Hz from a fixed array (no heap), for ticks in [from, to).
class ScriptedSource final : public FrameSource {
 public:
  ScriptedSource(long from_tick, long to_tick) : from_(from_tick), to_(to_tick) {}
  std::size_t poll(std::int64_t now_ns, std::size_t max_frames, FrameReceiver& to) override {
    const long k = (now_ns - test::tick_ns(0)) / Monitor::kTick_ns;
    if (k < from_ || k >= to_ || max_frames < 2) return 0;
    std::size_t n = 0;
    if (k % 2 == 0) {
      to.receive(can::encode(can::VehicleMotion{250.0, 0.0, true, vm_.next()}).frame, now_ns);
      ++n;
    }
    if (k % 10 == 0) {
      to.receive(can::encode(can::TrackGeometry{k > 1000 ? 1.0 / 2000.0 : 0.0, 100.0, true, tg_.next()}).frame, now_ns);
      ++n;
    }
    return n;
  }
  bool degraded() const override { return false; }
  void discard() override { ++discards; }
  long discards = 0;

 private:
  long from_, to_;
  can::E2eCounter vm_, tg_;
};

class CountingSink final : public FrameSink {
 public:
  void send(const TickFrames& out, const TickContext& tick) override {
    ++ticks;
    frames += static_cast<std::uint64_t>(out.count);
    health += tick.has_health ? 1 : 0;
  }
  std::uint64_t ticks = 0, frames = 0, health = 0;
};

}  // namespace

TEST(MonitorLoopNoHeap, FourThousandTicksWithAFallbackTakingOverAllocateNothing) {
  const CurvingMap& map = test::builtin_curving_map();
  auto m = std::make_unique<CanMonitor>(test::default_settings(), &map);
  ScriptedSource primary(0, 2000), fallback(0, 4000);  // the primary goes silent at tick 2000
  CountingSink sink;
  VirtualTickClock clock(test::tick_ns(0), test::tick_ns(3999));
  MonitorLoop loop(*m, clock, MonitorLoopPorts{&primary, &fallback, {&sink, nullptr}});
  long ticks = 0;
  {
    test::AllocGuard guard;
    while (loop.step()) ++ticks;
    EXPECT_EQ(guard.allocations(), 0U) << "heap allocations in the loop body";
  }
  EXPECT_EQ(ticks, 4001);  // up to and including the first tick after the last
  EXPECT_EQ(sink.ticks, 4001U);
  EXPECT_GE(sink.frames, 4U * 4001U);
  EXPECT_EQ(sink.health, 21U);  // 1 Hz over 20 s, from the first tick
  // While the primary delivers, the fallback is drained unread; 100 ms after it stops, the fallback feeds.
  EXPECT_GE(fallback.discards, 1999);
  EXPECT_GT(loop.counters().frames_from_fallback, 0U);
  EXPECT_EQ(loop.counters().frames_from_primary, 1000U + 200U);
}
