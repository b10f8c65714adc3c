// A model that cannot run is a fault the train hears about (docs/criteria.md 5.5): a model reset
// raises warning, reason model fault, on the reset's own tick, flagged (DS_Flags bit 3) and counted,
// in the report and in the DerailmentAlert frame; it clears by the hysteresis, unless the model
// resets again within Monitor::kModelFaultLatch_ns, which latches it until restart. The resets are
// forced with the test hook (this binary links derail_monitor_test_hooks), and one is real: a
// vehicle that resets on every tick (the hardening issue's 5e-324 kg carbody, past the readers).
#include <gtest/gtest.h>

#include "derail/can/frame_set.hpp"
#include "monitor_support.hpp"
#include "monitor_test_access.hpp"

using namespace derail;
using namespace derail::monitor;

namespace {

constexpr long kTicksPerSecond = 200;

// DA_Level and DA_Reason of a DerailmentAlert frame (0x220), straight from its bits.
struct SentAlert {
  bool sent = false;
  int level = -1;
  int reason = -1;
};
SentAlert alert_frame(const TickFrames& out) {
  SentAlert a;
  for (int i = 0; i < out.count; ++i) {
    const can::CanFrame& f = out.frame[static_cast<unsigned>(i)];
    if (f.id != 0x220) continue;
    a.sent = true;
    a.level = f.data[1] >> 4;   // DA_Level: bits 12..15
    a.reason = f.data[4] >> 4;  // DA_Reason: bits 36..39
  }
  return a;
}

struct MonitorRun {
  CanMonitor m{test::default_settings(), nullptr};
  test::InputFeeder in;
  TickFrames out;
  long k = 0;
  const TickReport& tick() {
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    ++k;
    return r;
  }
  void ticks(long n) {
    for (long i = 0; i < n; ++i) tick();
  }
};

}  // namespace

TEST(ModelFault, TheHookIsCompiledIntoThisTest) {
  MonitorRun run;
  run.ticks(10);
  MonitorTestAccess::force_model_reset(run.m);
  run.tick();
  EXPECT_FALSE(MonitorTestAccess::request_pending(run.m)) << "the tick of this binary has no test hook";
  EXPECT_EQ(run.m.counters().model_resets, 1u);
}

TEST(ModelFault, AForcedResetRaisesWarningModelFaultOnItsOwnTickThenClears) {
  MonitorRun run;
  run.in.speed_kmh = 200.0;
  run.ticks(2 * kTicksPerSecond);
  ASSERT_EQ(run.m.report().alert.level, AlertLevel::normal);
  ASSERT_EQ(run.m.counters().model_resets, 0u);

  MonitorTestAccess::force_model_reset(run.m);
  const TickReport& r = run.tick();
  EXPECT_GE(r.alert.level, AlertLevel::warning);
  EXPECT_EQ(r.alert.reason, AlertReason::model_fault);
  EXPECT_NE(r.flags & monitor::status_flag::model_reset, 0);
  EXPECT_NE(r.model_status & model::kStatusModelReset, 0u);
  EXPECT_EQ(run.m.counters().model_resets, 1u);
  const SentAlert sent = alert_frame(run.out);  // a level change: the alert goes out at once
  ASSERT_TRUE(sent.sent);
  EXPECT_EQ(sent.level, static_cast<int>(AlertLevel::warning));
  EXPECT_EQ(sent.reason, static_cast<int>(AlertReason::model_fault));
  EXPECT_EQ(monitor::label(AlertReason::model_fault), "model fault");
  EXPECT_FALSE(run.m.model_fault_latched());

  // The flag's second, then the hold: warning model fault throughout, normal after both.
  long cleared_at = -1;
  for (long n = 1; n < 4 * kTicksPerSecond; ++n) {
    const TickReport& t = run.tick();
    if (t.alert.level == AlertLevel::normal) {
      cleared_at = n;
      break;
    }
    ASSERT_EQ(t.alert.level, AlertLevel::warning) << n;
    ASSERT_EQ(t.alert.reason, AlertReason::model_fault) << n;
  }
  EXPECT_GE(cleared_at, 2 * kTicksPerSecond - 2);
  EXPECT_LE(cleared_at, 2 * kTicksPerSecond + 2);
  EXPECT_EQ(run.m.report().flags & monitor::status_flag::model_reset, 0);
}

TEST(ModelFault, ASecondResetWithinTheLatchTimeLatchesItUntilRestart) {
  MonitorRun run;
  run.ticks(kTicksPerSecond);
  MonitorTestAccess::force_model_reset(run.m);
  run.ticks(5 * kTicksPerSecond);  // cleared by now
  ASSERT_EQ(run.m.report().alert.level, AlertLevel::normal);
  ASSERT_FALSE(run.m.model_fault_latched());
  MonitorTestAccess::force_model_reset(run.m);  // 5 s after the first: within 10 s
  const TickReport& r = run.tick();
  EXPECT_EQ(r.alert.level, AlertLevel::warning);
  EXPECT_EQ(r.alert.reason, AlertReason::model_fault);
  EXPECT_TRUE(run.m.model_fault_latched());
  EXPECT_EQ(run.m.counters().model_resets, 2u);
  for (long n = 0; n < 30 * kTicksPerSecond; ++n) {  // the model runs fine again: the fault stays
    const TickReport& t = run.tick();
    ASSERT_EQ(t.alert.level, AlertLevel::warning) << n;
    ASSERT_EQ(t.alert.reason, AlertReason::model_fault) << n;
    ASSERT_NE(t.flags & monitor::status_flag::model_reset, 0) << n;
  }
  // The alert keeps going out at 10 Hz with the reason.
  const SentAlert sent = [&] {
    SentAlert a;
    for (int i = 0; i < 20 && !a.sent; ++i) {
      run.tick();
      a = alert_frame(run.out);
    }
    return a;
  }();
  ASSERT_TRUE(sent.sent);
  EXPECT_EQ(sent.reason, static_cast<int>(AlertReason::model_fault));
  // A restart (a new monitor) starts normal.
  MonitorRun again;
  again.ticks(kTicksPerSecond);
  EXPECT_EQ(again.m.report().alert.level, AlertLevel::normal);
}

TEST(ModelFault, ASecondResetAfterTheLatchTimeDoesNotLatch) {
  MonitorRun run;
  run.ticks(kTicksPerSecond);
  MonitorTestAccess::force_model_reset(run.m);
  run.ticks(11 * kTicksPerSecond);
  MonitorTestAccess::force_model_reset(run.m);
  const TickReport& r = run.tick();
  EXPECT_EQ(r.alert.reason, AlertReason::model_fault);
  EXPECT_FALSE(run.m.model_fault_latched());
  run.ticks(3 * kTicksPerSecond);
  EXPECT_EQ(run.m.report().alert.level, AlertLevel::normal);
}

// No hook: a vehicle the model cannot run resets on every tick (the parameter readers refuse it;
// here it is handed to the monitor directly). The old monitor stayed normal through it.
TEST(ModelFault, AVehicleThatResetsEveryTickIsAtWarningModelFaultLatched) {
  MonitorSettings s = test::default_settings();
  s.vehicle.carbody_mass_kg = 5e-324;
  CanMonitor m(s, nullptr);
  test::InputFeeder in;
  in.speed_kmh = 200.0;
  TickFrames out;
  for (long k = 0; k < 400; ++k) {
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    if (m.counters().model_resets > 0) {
      ASSERT_GE(r.alert.level, AlertLevel::warning) << k;
      if (r.alert.level == AlertLevel::warning) ASSERT_EQ(r.alert.reason, AlertReason::model_fault) << k;
    }
  }
  EXPECT_GE(m.counters().model_resets, 300u);
  EXPECT_TRUE(m.model_fault_latched());
}

// The alert logic alone: the condition is warning, first in the warning tie order; critical wins.
TEST(ModelFault, AlertLogicRanksTheModelFaultAtWarningFirst) {
  AlertLogic logic;
  AlertInputs in;
  in.model_fault = true;
  in.dq = 0.9;  // a warning Y/Q too: the model fault is the reason
  in.dq_wheel = 1;
  AlertOutput o = logic.update(in, 0.005);
  EXPECT_EQ(o.level, AlertLevel::warning);
  EXPECT_EQ(o.reason, AlertReason::model_fault);
  in.dq = 1.3;
  o = logic.update(in, 0.005);
  EXPECT_EQ(o.level, AlertLevel::critical);
  EXPECT_EQ(o.reason, AlertReason::dq_now);
  in.dq = 0.0;
  in.model_fault = false;
  for (int i = 0; i < 400; ++i) o = logic.update(in, 0.005);
  EXPECT_EQ(o.level, AlertLevel::normal);
}
