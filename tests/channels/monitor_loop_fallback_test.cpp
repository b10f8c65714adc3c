// The loop body's fallback input (DDS behind CAN) comes in while the primary delivers no input
// frame: a paired channel's records on CAN are frames but not inputs, and must not keep the
// fallback out (the two channels would then take the fallback's inputs at different ticks).
#include <gtest/gtest.h>

#include <cstdint>

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/can_monitor.hpp"
#include "derail/monitor/check_frames.hpp"
#include "derail/monitor/monitor_loop.hpp"

namespace derail::monitor {
namespace {

MonitorSettings settings() {
  MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  return s;
}

// CAN: every tick either the checker's three record frames or one speed frame.
class CanBus final : public FrameSource {
 public:
  explicit CanBus(bool inputs) : inputs_(inputs) {}
  std::size_t poll(std::int64_t now_ns, std::size_t, FrameReceiver& to) override {
    if (inputs_) {
      const can::VehicleMotion m{.speed_kmh = 100.0, .accel_mps2 = 0.0, .valid = true, .counter = counter_++};
      to.receive(can::encode(m).frame, now_ns);
      return 1;
    }
    ChannelCheck record;
    record.tick = tick_++;
    const CheckFrames frames = make_check_frames(PairRole::checker, record);
    for (const can::CanFrame& f : frames.frames) to.receive(f, now_ns);
    return frames.frames.size();
  }
  bool degraded() const override { return false; }

 private:
  bool inputs_;
  std::uint8_t counter_ = 0;
  std::uint32_t tick_ = 0;
};

// DDS: one speed sample every tick.
class DdsInputs final : public FrameSource {
 public:
  std::size_t poll(std::int64_t now_ns, std::size_t, FrameReceiver& to) override {
    InputSample s;
    s.motion = MotionInput{100.0 / 3.6, 0.0, true};
    to.receive(s, now_ns);
    ++polled;
    return 1;
  }
  bool degraded() const override { return false; }
  void discard() override { ++discarded; }
  int polled = 0;
  int discarded = 0;
};

TEST(MonitorLoopFallback, RecordFramesOnTheBusDoNotKeepTheFallbackInputOut) {
  CanMonitor m(settings(), nullptr);
  CanBus can(false);
  DdsInputs dds;
  VirtualTickClock clock(0, 999 * Monitor::kTick_ns);
  MonitorLoop loop(m, clock, MonitorLoopPorts{&can, &dds, {}});
  int ticks = 0;
  while (loop.step()) ++ticks;
  ASSERT_GE(ticks, 1000);
  EXPECT_EQ(dds.polled, ticks);
  EXPECT_EQ(dds.discarded, 0);
  EXPECT_EQ(m.counters().inputs_received, static_cast<std::uint64_t>(ticks))
      << "the fallback's samples, not the records";
}

TEST(MonitorLoopFallback, InputFramesOnThePrimaryKeepTheFallbackOut) {
  CanMonitor m(settings(), nullptr);
  CanBus can(true);
  DdsInputs dds;
  VirtualTickClock clock(0, 999 * Monitor::kTick_ns);
  MonitorLoop loop(m, clock, MonitorLoopPorts{&can, &dds, {}});
  int ticks = 0;
  while (loop.step()) ++ticks;
  ASSERT_GE(ticks, 1000);
  EXPECT_EQ(dds.polled, 0);
  EXPECT_EQ(dds.discarded, ticks);
}

}  // namespace
}  // namespace derail::monitor
