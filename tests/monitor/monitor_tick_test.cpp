// The whole tick: inputs lost, a flood of bad frames while valid inputs continue, bus-off, and the
// prediction ahead raising caution before a too-fast curve is reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "derail/monitor/curving_map.hpp"
#include "monitor_support.hpp"
#include "support/builtin_map.hpp"

using namespace derail;
using namespace derail::monitor;

TEST(MonitorTick, SteadyCruiseIsNormalWithNoFlags) {
  CanMonitor m(test::default_settings(), nullptr);
  test::InputFeeder in;
  TickFrames out;
  for (long k = 0; k < 400; ++k) {
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    if (k > 20) {
      ASSERT_EQ(r.alert.level, AlertLevel::normal) << "tick " << k;
      ASSERT_EQ(r.flags, 0) << "tick " << k;
    }
    ASSERT_GE(out.count, 4);
  }
  EXPECT_NEAR(m.report().distance_m, 300.0 / 3.6 * 400 * 0.005, 1.0);
  EXPECT_EQ(m.counters().inputs_rejected, 0u);
}

TEST(MonitorTick, StaleSpeedGivesCautionInputsLostThenWarningWhenUntrusted) {
  CanMonitor m(test::default_settings(), nullptr);
  test::InputFeeder in;
  TickFrames out;
  long k = 0;
  for (; k < 200; ++k) {
    in.feed(m, k, test::tick_ns(k));
    m.tick(test::tick_ns(k), out);
  }
  ASSERT_EQ(m.report().alert.level, AlertLevel::normal);
  in.send_speed = false;  // the speed sensor goes silent
  long caution_at = -1, warning_at = -1;
  for (long n = 0; n < 600; ++n, ++k) {
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    if (caution_at < 0 && r.alert.level == AlertLevel::caution) {
      caution_at = n;
      EXPECT_EQ(r.alert.reason, AlertReason::inputs_lost);
      EXPECT_NE(r.flags & monitor::status_flag::speed_input_stale, 0);
    }
    if (warning_at < 0 && r.alert.level == AlertLevel::warning) {
      warning_at = n;
      EXPECT_EQ(r.alert.reason, AlertReason::inputs_lost);
    }
  }
  // Last speed frame at the silence's start - 10 ms; stale beyond 100 ms, untrusted beyond 2 s.
  EXPECT_GE(caution_at, 17);
  EXPECT_LE(caution_at, 21);
  EXPECT_GE(warning_at, 395);
  EXPECT_LE(warning_at, 401);
}

TEST(MonitorTick, FloodOfBadFramesDoesNotDisturbValidInputs) {
  CanMonitor m(test::default_settings(), nullptr);
  test::InputFeeder in;
  TickFrames out;
  can::E2eCounter c;
  std::uint64_t bad = 0;
  for (long k = 0; k < 1000; ++k) {
    in.feed(m, k, test::tick_ns(k));
    // 10 000 bad frames per second: 50 per tick, half with a broken CRC, half correctly protected
    // but repeating the last valid counter (a frozen sender).
    for (int i = 0; i < 50; ++i) {
      can::CanFrame f =
          can::encode(can::VehicleMotion{600.0, 0.0, true, i % 2 == 0 ? c.next() : in.last_vm_counter}).frame;
      if (i % 2 == 0) f.data[0] ^= 0x5A;
      m.receive(f, test::tick_ns(k));
      ++bad;
    }
    const TickReport& r = m.tick(test::tick_ns(k), out);
    if (k > 20) {
      ASSERT_EQ(r.alert.level, AlertLevel::normal) << "tick " << k;
      ASSERT_NE(r.flags & monitor::status_flag::frames_rejected_last_second, 0);
      ASSERT_EQ(r.flags & monitor::status_flag::speed_input_stale, 0);
      ASSERT_NEAR(r.speed_mps, 300.0 / 3.6, 1e-9);  // the bogus 600 km/h never got in
    }
  }
  EXPECT_GE(m.counters().inputs_rejected, bad / 2);
}

TEST(MonitorTick, BusOffSetsItsFlagAndRecoveryClearsIt) {
  CanMonitor m(test::default_settings(), nullptr);
  test::InputFeeder in;
  TickFrames out;
  for (long k = 0; k < 100; ++k) {
    in.feed(m, k, test::tick_ns(k));
    RuntimeStatus rs;
    rs.can_degraded = k >= 40 && k < 70;
    m.set_runtime_status(rs);
    const TickReport& r = m.tick(test::tick_ns(k), out);
    EXPECT_EQ((r.flags & monitor::status_flag::can_error_passive_or_bus_off) != 0, rs.can_degraded) << k;
  }
}

TEST(MonitorTick, PredictionRaisesCautionBeforeATooFastCurve) {
  const CurvingMap& map = test::builtin_curving_map();
  CanMonitor m(test::default_settings(), &map);
  test::InputFeeder in;
  in.speed_kmh = 300.0;
  in.preview_distance_m = 800.0;  // R = 1000 m without cant 800 m ahead: far too fast
  in.preview_curvature_per_m = 1.0 / 1000.0;
  TickFrames out;
  long caution_at = -1;
  for (long k = 0; k < 400; ++k) {
    in.preview_distance_m = 800.0 - model::kmh_to_mps(300.0) * static_cast<double>(k) * Monitor::kTick_s;
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    if (caution_at < 0 && k > 20 && r.alert.level >= AlertLevel::caution) {
      caution_at = k;
      EXPECT_EQ(r.alert.reason, AlertReason::dq_predicted_ahead);
      EXPECT_TRUE(r.predicted_valid);
      EXPECT_LT(r.safe_speed_kmh, 300.0);
      EXPECT_GT(r.safe_speed_kmh, 100.0);
      EXPECT_GT(r.time_to_curve_s, 5.0);
    }
  }
  EXPECT_GT(caution_at, 0);
  EXPECT_LT(caution_at, 60);  // within the first preview frames, seconds before the curve
}

// The flanging wheel's live contact angle reaches the monitor with Nadal's limit for it: on a curve
// far too sharp for the speed (R 300 m at 130 km/h without cant: 4.3 m/s^2) a bogie's leading outer
// wheel runs up onto its flank (S1002's 70 degree flank plus the roll: 70.2 degrees), and the live
// limit is Nadal of that angle with the configured friction (0.36: 1.21).
TEST(MonitorTick, LiveNadalLimitOfTheFlangingWheelFromTheModelsContactAngle) {
  MonitorSettings settings = test::default_settings();
  settings.alerts.friction = 0.36;
  CanMonitor m(settings, nullptr);
  test::InputFeeder in;
  in.speed_kmh = 130.0;
  in.curvature_per_m = 1.0 / 300.0;
  in.send_preview = false;
  TickFrames out;
  double largest = 0.0;
  int wheel = -1;
  for (long k = 0; k < 2400; ++k) {
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    if (k > 1600 && r.flanging_contact_angle_rad > largest) {
      largest = r.flanging_contact_angle_rad;
      wheel = r.flanging_wheel;
      EXPECT_NEAR(r.live_nadal_dq, monitor::nadal_limit_rad(r.flanging_contact_angle_rad, 0.36), 1e-12);
    }
  }
  // The outer (right) wheel of a bogie's leading wheelset.
  EXPECT_TRUE(wheel == model::wheel_index(0, 1) || wheel == model::wheel_index(2, 1)) << model::wheel_name(wheel);
  EXPECT_NEAR(largest * 180.0 / M_PI, 70.2, 0.5);
  EXPECT_NEAR(monitor::nadal_limit_rad(largest, 0.36), 1.21, 0.03);
}

// The criteria's Nadal limits follow the model's live contact angle (contact_angle_hook.hpp): on the
// same too-sharp curve with the configured flange angle at 80 degrees (FRA Nadal 1.35 at mu 0.5),
// every tick's FRA single-wheel limit is the lowest of Nadal at each flange contact's live angle
// (from 45 degrees at the flange root up to the 70.2 degree flank) and the configured one elsewhere
// (1e-9), and the limits come down well below the configured ones; the conical contact, which has
// no flank, keeps the configured 1.35 and 1.85 on every tick.
TEST(MonitorTick, CriteriaNadalLimitsFollowTheLiveContactAngleOfTheFlangingWheel) {
  const auto nadal_deg = [](double deg, double mu) {
    const double t = std::tan(deg * M_PI / 180.0);
    return (t - mu) / (1.0 + mu * t);
  };
  for (const model::ContactModel contact : {model::ContactModel::profile, model::ContactModel::conical}) {
    MonitorSettings settings = test::default_settings();
    settings.vehicle.contact_model = contact;
    settings.criteria.flange_angle_deg = 80.0;
    CanMonitor m(settings, nullptr);
    test::InputFeeder in;
    in.speed_kmh = 130.0;
    in.curvature_per_m = 1.0 / 300.0;
    in.send_preview = false;
    TickFrames out;
    double fra_min = 1e9, weinstock_min = 1e9;
    int checked = 0;
    for (long k = 0; k < 2400; ++k) {
      in.feed(m, k, test::tick_ns(k));
      const TickReport& r = m.tick(test::tick_ns(k), out);
      if (k <= 1600) continue;
      fra_min = std::min(fra_min, r.criteria.wheel_nadal_min);
      weinstock_min = std::min(weinstock_min, r.criteria.weinstock_limit_min);
      // The FRA limit is the lowest over the wheels: Nadal of each flange contact's live angle, the
      // configured 80 degrees elsewhere.
      const model::ForceSample& s = m.vehicle().output().sample.back();
      double expected = nadal_deg(80.0, 0.5);
      for (const model::WheelOutput& w : s.wheel) {
        double a = 0.0;
        if (model_contact_angle(w, a)) expected = std::min(expected, nadal_deg(a * 180.0 / M_PI, 0.5));
      }
      EXPECT_NEAR(r.criteria.wheel_nadal_min, expected, 1e-9) << k;
      ++checked;
    }
    EXPECT_EQ(checked, 799);
    if (contact == model::ContactModel::profile) {
      EXPECT_LT(fra_min, nadal_deg(80.0, 0.5) - 0.3);
      EXPECT_LT(weinstock_min, nadal_deg(80.0, 0.5) + 0.5 - 0.3);
      EXPECT_GE(fra_min, nadal_deg(45.0, 0.5) - 1e-9);  // no flange contact below 45 degrees
    } else {
      EXPECT_NEAR(fra_min, nadal_deg(80.0, 0.5), 1e-12);
      EXPECT_NEAR(weinstock_min, nadal_deg(80.0, 0.5) + 0.5, 1e-12);
    }
  }
}
