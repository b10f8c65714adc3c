// Two channels of the same monitor, compared every tick: equal records while both are sound, a
// latched disagreement within two ticks of a fault in either, and the safe state it raises.
#include "derail/monitor/cross_check.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>

#include "derail/can/frame_set.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/can_output_schedule.hpp"
#include "derail/monitor/channel_check.hpp"
#include "derail/monitor/monitor.hpp"
#include "monitor/monitor_test_access.hpp"

namespace derail::monitor {
namespace {

constexpr std::int64_t kStart_ns = 1'000'000'000;
constexpr int kCurveFromTick = 200;

std::int64_t tick_time_ns(std::uint32_t k) { return kStart_ns + static_cast<std::int64_t>(k) * Monitor::kTick_ns; }

// A monitor whose every input is folded into the tick's digest: one channel of the pair.
struct Channel {
  std::unique_ptr<Monitor> monitor;
  InputDigest digest;
  std::uint32_t tick = 0;
  TickReport last;

  Channel() {
    MonitorSettings s;
    s.vehicle = model::default_high_speed_vehicle();
    monitor = std::make_unique<Monitor>(s, nullptr);
  }
  void receive(const InputSample& sample, std::int64_t rx_ns) {
    monitor->receive(sample, rx_ns);
    digest.add(sample);
  }
  ChannelCheck step() {
    last = monitor->tick(tick_time_ns(tick));
    const ChannelCheck c = make_check(tick, digest, last, monitor->vehicle());
    digest.begin_tick();
    ++tick;
    return c;
  }
};

// The run's inputs for tick k: speed at 100 Hz, geometry at 20 Hz; R 1500 m with 150 mm of cant
// from tick 200, at 230 km/h (near the ideal-track safe speed there: the flange works).
void feed(Channel& c, std::uint32_t k) {
  const std::int64_t rx = tick_time_ns(k) - 1'000'000;
  if (k % 2 == 0) {
    InputSample s;
    s.motion = MotionInput{230.0 / 3.6, 0.0, true};
    c.receive(s, rx);
  }
  if (k % 10 == 0) {
    InputSample s;
    const bool curve = k >= kCurveFromTick;
    s.geometry = GeometryInput{curve ? 1.0 / 1500.0 : 0.0, curve ? 0.150 : 0.0, true};
    c.receive(s, rx);
  }
}

// Runs both channels tick by tick up to `ticks`; `before_b` may corrupt the checker before its tick.
template <class Fault>
void run_pair(Channel& a, Channel& b, CrossCheck& check, std::uint32_t ticks, Fault before_b) {
  for (std::uint32_t k = 0; k < ticks; ++k) {
    feed(a, k);
    feed(b, k);
    const ChannelCheck master = a.step();
    before_b(k);
    const ChannelCheck own = b.step();
    check.on_period();
    check.compare(master, own, b.last.safe_speed_kmh);
  }
}

TEST(CrossCheck, TwoSoundChannelsAgreeOnEveryTickOf3000) {
  Channel a, b;
  CrossCheck check;
  run_pair(a, b, check, 3000, [](std::uint32_t) {});
  EXPECT_FALSE(check.verdict().failed()) << to_string(check.verdict().cause) << " at " << check.verdict().tick;
  EXPECT_EQ(check.verdict().agreed_ticks, 3000u);
  // The run reached the flange: the comparison covered a tick that does something.
  EXPECT_GT(a.last.dq_processed_max, 0.2);
}

TEST(CrossCheck, OneBitOfTheCheckersModelStateFlippedIsCaughtWithinTwoTicks) {
  for (const int bit : {0, 20, 51, 62}) {
    Channel a, b;
    CrossCheck check;
    constexpr std::uint32_t kFault = 1000;
    run_pair(a, b, check, 1100, [&](std::uint32_t k) {
      if (k != kFault) return;
      model::VehicleState st = MonitorTestAccess::vehicle(*b.monitor).state();
      st.q[3] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(st.q[3]) ^ (std::uint64_t{1} << bit));
      MonitorTestAccess::vehicle(*b.monitor).set_state(st);
    });
    const PairVerdict& v = check.verdict();
    ASSERT_TRUE(v.failed()) << "bit " << bit;
    EXPECT_GE(v.tick, kFault) << "bit " << bit;
    EXPECT_LE(v.tick, kFault + 1) << "bit " << bit;
    EXPECT_EQ(v.agreed_ticks, kFault) << "bit " << bit;
  }
}

TEST(CrossCheck, AnInputOnlyOneChannelReceivedIsADisagreementAtItsTick) {
  Channel a, b;
  CrossCheck check;
  run_pair(a, b, check, 600, [&](std::uint32_t k) {
    if (k != 500) return;
    InputSample extra;
    extra.motion = MotionInput{230.0 / 3.6, 0.0, true};
    b.receive(extra, tick_time_ns(k) - 500'000);
  });
  EXPECT_EQ(check.verdict().cause, Disagreement::inputs);
  EXPECT_EQ(check.verdict().tick, 500u);
}

TEST(CrossCheck, AStalledMasterFailsThePairOnceItsRecordIsMissingForMoreThanTwoPeriods) {
  Channel a, b;
  CrossCheck check;
  run_pair(a, b, check, 300, [](std::uint32_t) {});
  ASSERT_FALSE(check.verdict().failed());
  check.on_period();
  check.on_period();
  EXPECT_FALSE(check.verdict().failed()) << "two periods without a record are within the limit";
  check.on_period();
  EXPECT_EQ(check.verdict().cause, Disagreement::check_missing);
  EXPECT_EQ(check.verdict().tick, 300u);
}

TEST(CrossCheck, RefusedRecordsAreCountedAndFailThePairOnlyPastTheLimit) {
  CrossCheck check;
  ChannelCheck r;
  check.compare(r, r, 200.0);
  check.on_period();
  check.refuse_record();
  check.on_period();
  check.refuse_record();
  EXPECT_FALSE(check.verdict().failed());
  EXPECT_EQ(check.refused_records(), 2u);
  check.on_period();
  EXPECT_EQ(check.verdict().cause, Disagreement::check_missing);
}

TEST(CrossCheck, AMasterRestartedMidRunIsOutOfStep) {
  Channel a, b;
  CrossCheck check;
  run_pair(a, b, check, 400, [](std::uint32_t) {});
  Channel restarted;
  feed(restarted, 0);
  feed(b, 400);
  const ChannelCheck master = restarted.step();  // tick 0 again
  const ChannelCheck own = b.step();
  check.compare(master, own, b.last.safe_speed_kmh);
  EXPECT_EQ(check.verdict().cause, Disagreement::out_of_step);
}

TEST(CrossCheck, TheFirstDisagreementIsLatched) {
  CrossCheck check;
  ChannelCheck m{.tick = 0, .input_count = 1, .inputs_digest = 7, .report_hash = 1, .state_hash = 2};
  ChannelCheck own = m;
  own.report_hash = 9;
  check.compare(m, own, 100.0);
  ASSERT_EQ(check.verdict().cause, Disagreement::decision);
  m.tick = 1;
  check.compare(m, m, 100.0);  // agreeing again does not clear it
  EXPECT_EQ(check.verdict().cause, Disagreement::decision);
  EXPECT_EQ(check.verdict().tick, 0u);
}

TEST(CrossCheck, TheReportHashSeesTheDecisionAndNotThePortsOwnTimings) {
  TickReport r;
  r.alert.level = AlertLevel::caution;
  TickReport timings = r;
  timings.cycle_max_us = 4000;
  timings.overruns = 3;
  EXPECT_EQ(report_hash(r), report_hash(timings));
  TickReport level = r;
  level.alert.level = AlertLevel::warning;
  EXPECT_NE(report_hash(r), report_hash(level));
  TickReport speed = r;
  speed.safe_speed_kmh = std::nextafter(speed.safe_speed_kmh, 1.0);
  EXPECT_NE(report_hash(r), report_hash(speed));
}

TEST(CrossCheck, TheSafeStateRaisesWarningWithItsReasonAndHoldsTheLastAgreedSafeSpeed) {
  CrossCheck check;
  const ChannelCheck m{};
  check.compare(m, m, 180.0);
  ChannelCheck other = m;
  other.tick = 1;
  ChannelCheck own = other;
  own.state_hash = 1;
  check.compare(other, own, 240.0);
  ASSERT_TRUE(check.verdict().failed());

  TickReport normal;
  normal.safe_speed_kmh = 250.0;
  apply_pair_verdict(check.verdict(), check.config(), normal);
  EXPECT_EQ(normal.alert.level, AlertLevel::warning);
  EXPECT_EQ(normal.alert.reason, AlertReason::channel_disagreement);
  EXPECT_TRUE(normal.alert_due);
  EXPECT_DOUBLE_EQ(normal.safe_speed_kmh, 180.0);
  EXPECT_EQ(normal.fault, MonitorFault::channel_disagreement);

  // The health frame says it too (MH_Fault 3, bits 12..15 of byte 1).
  normal.health_due = true;
  CanOutputSchedule schedule;
  TickFrames frames;
  schedule.frames(normal, frames);
  int health_frames = 0;
  for (int i = 0; i < frames.count; ++i) {
    const can::CanFrame& f = frames.frame[static_cast<std::size_t>(i)];
    if (f.id != static_cast<std::uint32_t>(can::MessageId::monitor_health)) continue;
    ++health_frames;
    EXPECT_EQ(f.data[1] >> 4, static_cast<int>(MonitorFault::channel_disagreement));
  }
  EXPECT_EQ(health_frames, 1);

  TickReport critical;
  critical.alert.level = AlertLevel::critical;
  critical.safe_speed_kmh = 120.0;
  apply_pair_verdict(check.verdict(), check.config(), critical);
  EXPECT_EQ(critical.alert.level, AlertLevel::critical) << "never lowered";
  EXPECT_DOUBLE_EQ(critical.safe_speed_kmh, 120.0) << "the lower of the two";
}

TEST(CrossCheck, APairThatNeverAgreedAdvisesStandstill) {
  CrossCheck check;
  ChannelCheck m{};
  ChannelCheck own = m;
  own.inputs_digest = 5;
  check.compare(m, own, 200.0);
  TickReport r;
  r.safe_speed_kmh = 200.0;
  apply_pair_verdict(check.verdict(), check.config(), r);
  EXPECT_DOUBLE_EQ(r.safe_speed_kmh, 0.0);
}

}  // namespace
}  // namespace derail::monitor
