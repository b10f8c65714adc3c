// Input staleness and trust, by receive time.
#include "derail/monitor/input_state.hpp"

#include <gtest/gtest.h>

using namespace derail::monitor;

namespace {
constexpr std::int64_t ms(double v) { return static_cast<std::int64_t>(v * 1e6); }
}  // namespace

TEST(InputState, NothingReceivedIsStaleAndUntrusted) {
  const InputState s;
  const InputSnapshot snap = s.snapshot(ms(1000));
  EXPECT_FALSE(snap.have_speed);
  EXPECT_TRUE(snap.speed_stale);
  EXPECT_TRUE(snap.geometry_stale);
  EXPECT_TRUE(snap.untrusted);
}

TEST(InputState, SpeedStaleAfter100msGeometryAfter500msUntrustedAfter2s) {
  InputState s;
  s.on_motion({300.0 / 3.6, 0.1, true}, ms(0));
  s.on_geometry({1.0 / 6000.0, 0.150, true}, ms(0));
  EXPECT_FALSE(s.snapshot(ms(100)).speed_stale);
  EXPECT_TRUE(s.snapshot(ms(101)).speed_stale);
  EXPECT_FALSE(s.snapshot(ms(500)).geometry_stale);
  EXPECT_TRUE(s.snapshot(ms(501)).geometry_stale);
  EXPECT_FALSE(s.snapshot(ms(2000)).untrusted);
  EXPECT_TRUE(s.snapshot(ms(2001)).untrusted);
  const InputSnapshot snap = s.snapshot(ms(50));
  EXPECT_NEAR(snap.speed_mps, 300.0 / 3.6, 1e-12);
  EXPECT_NEAR(snap.cant_m, 0.150, 1e-15);
  EXPECT_NEAR(snap.speed_age_s, 0.05, 1e-12);
}

TEST(InputState, InvalidOrNonFiniteValuesRefreshNothing) {
  InputState s;
  s.on_motion({200.0 / 3.6, 0.0, true}, ms(0));
  s.on_motion({250.0 / 3.6, 0.0, false}, ms(90));  // VM_Valid = 0
  s.on_motion({std::numeric_limits<double>::quiet_NaN(), 0.0, true}, ms(95));
  const InputSnapshot snap = s.snapshot(ms(150));
  EXPECT_TRUE(snap.speed_stale);
  EXPECT_NEAR(snap.speed_mps, 200.0 / 3.6, 1e-12);
}

TEST(InputState, ConfigurableLimits) {
  InputState s(InputLimits{0.02, 0.05, 0.5});
  s.on_motion({100.0 / 3.6, 0.0, true}, ms(0));
  EXPECT_TRUE(s.snapshot(ms(21)).speed_stale);
  EXPECT_TRUE(s.snapshot(ms(501)).untrusted);
}

TEST(InputState, AtStartUpAnInputNotYetReceivedIsStaleOnlyOnceOverdue) {
  InputState s;
  s.set_start(ms(1000));
  EXPECT_FALSE(s.snapshot(ms(1050)).speed_stale);
  EXPECT_TRUE(s.snapshot(ms(1101)).speed_stale);
  EXPECT_FALSE(s.snapshot(ms(1400)).geometry_stale);
  EXPECT_TRUE(s.snapshot(ms(1501)).geometry_stale);
  EXPECT_TRUE(s.snapshot(ms(1050)).untrusted);  // no speed yet: nothing to trust
}
