// A master and a checker around two monitors, exchanging their records every period as their
// transports would: agreement while both are sound, a single lost record bridged, and a fault in
// either channel seen by both within two ticks, with the safe state on both channels' reports.
#include "derail/monitor/channel_pair.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>
#include <optional>

#include "derail/model/parameter_sets.hpp"
#include "monitor/monitor_test_access.hpp"

namespace derail::monitor {
namespace {

std::unique_ptr<Monitor> make_monitor() {
  MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  return std::make_unique<Monitor>(s, nullptr);
}

// What the bus carries in period k: speed at 100 Hz, geometry at 20 Hz; R 1500 m / 150 mm from
// tick 200 at 230 km/h.
std::optional<InputSample> motion_at(std::uint32_t k) {
  if (k % 2 != 0) return std::nullopt;
  InputSample s;
  s.motion = MotionInput{230.0 / 3.6, 0.0, true};
  return s;
}
std::optional<InputSample> geometry_at(std::uint32_t k) {
  if (k % 10 != 0) return std::nullopt;
  InputSample s;
  const bool curve = k >= 200;
  s.geometry = GeometryInput{curve ? 1.0 / 1500.0 : 0.0, curve ? 0.150 : 0.0, true};
  return s;
}

struct Pair {
  std::unique_ptr<Monitor> monitor_a = make_monitor();
  std::unique_ptr<Monitor> monitor_b = make_monitor();
  MasterChannel a{*monitor_a};
  CheckerChannel b{*monitor_b};
  TickReport last_a, last_b;
  std::uint32_t k = 0;
  std::optional<ChannelCheck> checker_record;  // published by b last period, reaching a now

  // One period: the bus's inputs reach both, a ticks and publishes, b runs a's tick (unless a's
  // record is lost) and publishes, a hears b's record of the period before.
  void period(bool lose_master_record = false, bool checker_stalled = false) {
    for (const auto& s : {motion_at(k), geometry_at(k)}) {
      if (!s) continue;
      a.receive(*s);
      b.receive(*s);
    }
    if (checker_record) a.on_checker_record(*checker_record);
    checker_record.reset();
    last_a = a.tick();
    if (!checker_stalled) {
      b.on_period();
      if (lose_master_record) {
        b.refuse_record();
      } else {
        last_b = b.on_master_record(a.record());
        checker_record = b.record();
      }
    }
    ++k;
  }
};

TEST(ChannelPair, MasterAndCheckerAgreeOnEveryTickOf3000WithRecordsExchangedOnePeriodLate) {
  Pair p;
  for (int i = 0; i < 3000; ++i) p.period();
  EXPECT_FALSE(p.a.verdict().failed()) << to_string(p.a.verdict().cause) << " at " << p.a.verdict().tick;
  EXPECT_FALSE(p.b.verdict().failed()) << to_string(p.b.verdict().cause) << " at " << p.b.verdict().tick;
  EXPECT_EQ(p.b.verdict().agreed_ticks, 3000u);
  EXPECT_EQ(p.a.verdict().agreed_ticks, 2999u);  // the last record is still on its way
  EXPECT_EQ(p.last_a.alert.level, p.last_b.alert.level);
  EXPECT_GT(p.last_a.dq_processed_max, 0.2);
}

TEST(ChannelPair, OneLostMasterRecordIsBridgedTwoInARowFailThePair) {
  Pair p;
  for (int i = 0; i < 500; ++i) p.period(i == 300);
  EXPECT_FALSE(p.b.verdict().failed()) << to_string(p.b.verdict().cause) << " at " << p.b.verdict().tick;
  EXPECT_FALSE(p.a.verdict().failed()) << to_string(p.a.verdict().cause) << " at " << p.a.verdict().tick;
  EXPECT_EQ(p.b.verdict().agreed_ticks, 499u) << "every tick but the bridged one compared";

  Pair q;
  for (int i = 0; i < 500; ++i) q.period(i == 300 || i == 301);
  EXPECT_EQ(q.b.verdict().cause, Disagreement::check_missing);
  EXPECT_TRUE(q.a.verdict().failed()) << "the master misses the checker's records as well";
}

TEST(ChannelPair, ABitFlippedInTheCheckersStateIsSeenByBothWithinTwoTicksAndNoNormalFollows) {
  Pair p;
  for (int i = 0; i < 1000; ++i) p.period();
  model::Vehicle& v = MonitorTestAccess::vehicle(*p.monitor_b);
  model::VehicleState st = v.state();
  st.q[10] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(st.q[10]) ^ (std::uint64_t{1} << 30));
  v.set_state(st);
  for (int i = 0; i < 2; ++i) p.period();
  ASSERT_TRUE(p.b.verdict().failed());
  ASSERT_TRUE(p.a.verdict().failed());
  EXPECT_EQ(p.b.verdict().tick, 1000u);
  EXPECT_EQ(p.a.verdict().tick, 1000u);
  for (int i = 0; i < 400; ++i) {
    p.period();
    ASSERT_GE(p.last_a.alert.level, AlertLevel::warning) << "period " << p.k;
    ASSERT_GE(p.last_b.alert.level, AlertLevel::warning) << "period " << p.k;
    ASSERT_EQ(p.last_a.alert.reason, AlertReason::channel_disagreement);
  }
}

TEST(ChannelPair, AnInputOnlyTheMasterReceivedFailsThePairAtThatTick) {
  Pair p;
  for (int i = 0; i < 400; ++i) p.period();
  InputSample extra;
  extra.motion = MotionInput{229.0 / 3.6, 0.0, true};
  p.a.receive(extra);
  p.period();
  p.period();
  EXPECT_EQ(p.b.verdict().cause, Disagreement::inputs);
  EXPECT_EQ(p.b.verdict().tick, 400u);
  EXPECT_TRUE(p.a.verdict().failed());
}

TEST(ChannelPair, AStalledCheckerFailsTheMasterAfterTwoPeriods) {
  Pair p;
  for (int i = 0; i < 300; ++i) p.period();
  for (int i = 0; i < 3; ++i) p.period(false, true);
  EXPECT_FALSE(p.a.verdict().failed()) << "still within the limit";
  p.period(false, true);
  EXPECT_EQ(p.a.verdict().cause, Disagreement::check_missing);
  EXPECT_GE(p.last_a.alert.level, AlertLevel::warning);
}

TEST(ChannelPair, AFullInputQueueRefusesAndCounts) {
  PendingInputs q;
  for (std::size_t i = 0; i < PendingInputs::kCapacity; ++i) ASSERT_TRUE(q.push(InputSample{}));
  EXPECT_FALSE(q.push(InputSample{}));
  EXPECT_FALSE(q.push_refused());
  EXPECT_EQ(q.overflowed(), 2u);
  EXPECT_EQ(q.size(), PendingInputs::kCapacity);
}

// A run of refusals waits as one entry and is handed on one by one, in order with the samples.
TEST(ChannelPair, RefusalsInARowTakeOneEntryAndAreDeliveredOneByOne) {
  PendingInputs q;
  InputSample speed;
  speed.motion = MotionInput{50.0, 0.0, true};
  ASSERT_TRUE(q.push(speed));
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(q.push_refused());
  ASSERT_TRUE(q.push(speed));
  EXPECT_EQ(q.size(), 1002u);
  for (std::size_t i = 3; i < PendingInputs::kCapacity; ++i) ASSERT_TRUE(q.push(speed)) << "entry " << i;
  EXPECT_FALSE(q.push(speed)) << "1000 refusals took one entry";

  // Delivered as the same inputs one by one would be: the digests agree.
  std::unique_ptr<Monitor> m = make_monitor();
  InputDigest by_queue, one_by_one;
  q.deliver(600, *m, 5'000'000, by_queue);
  EXPECT_EQ(q.size(), 1002u + (PendingInputs::kCapacity - 3) - 600);
  q.deliver(402, *m, 5'000'000, by_queue);
  one_by_one.add(speed);
  for (int i = 0; i < 1000; ++i) one_by_one.add_refused();
  one_by_one.add(speed);
  EXPECT_EQ(by_queue.value(), one_by_one.value());
  EXPECT_EQ(m->counters().inputs_rejected, 1000u);
}

}  // namespace
}  // namespace derail::monitor
