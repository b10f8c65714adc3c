// The monitor's output frames decode (through the codec, E2E included) to what was reported, and
// each message's alive counter advances by one per transmission.
#include "derail/monitor/output_frames.hpp"

#include <gtest/gtest.h>

#include "derail/can/e2e_receiver.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/can/messages.hpp"
#include "derail/monitor/criterion.hpp"

using namespace derail;
using namespace derail::monitor;

TEST(OutputFrames, StatusFramesDecodeToTheReportWithin1Lsb) {
  OutputFrames out;
  can::DerailmentStatus r;
  r.level = monitor::AlertLevel::warning;
  r.dq_max = 0.8123;
  r.wheel = wheel_code(1);
  r.flags = monitor::status_flag::flange_contact | monitor::status_flag::speed_input_stale;
  r.dq_limit = 1.2;
  r.counter = 9;  // replaced by the frame's own alive counter
  std::array<double, 8> dq{};
  for (int i = 0; i < 8; ++i) dq[static_cast<unsigned>(i)] = 0.1 * i - 0.3;
  const std::array<double, 4> sum_y_kN{12.3, -4.5, 0.0, 60.1};
  can::DerailmentCriteriaA ca_in;
  ca_in.exceeded = monitor::criterion_bit(monitor::Criterion::en14363_track_shift);
  ca_in.wheel_dq_2m = 0.612;
  can::DerailmentCriteriaB cb_in;
  cb_in.track_shift_kN = 44.4;
  cb_in.unloading_max = 0.31;
  can::E2eReceiver rs, ra, rb, rf, rca, rcb;
  for (int k = 0; k < 20; ++k) {  // across the counter wrap
    const auto frames = out.status(r, dq, sum_y_kN, ca_in, cb_in);
    can::DerailmentStatus s;
    can::DerailmentWheelsA a;
    can::DerailmentWheelsB b;
    can::AxleForces f;
    can::DerailmentCriteriaA ca;
    can::DerailmentCriteriaB cb;
    ASSERT_TRUE(can::decode(frames[0], rs, s).accepted()) << k;
    ASSERT_TRUE(can::decode(frames[1], ra, a).accepted()) << k;
    ASSERT_TRUE(can::decode(frames[2], rb, b).accepted()) << k;
    ASSERT_TRUE(can::decode(frames[3], rf, f).accepted()) << k;
    ASSERT_TRUE(can::decode(frames[4], rca, ca).accepted()) << k;
    ASSERT_TRUE(can::decode(frames[5], rcb, cb).accepted()) << k;
    EXPECT_EQ(ca.counter, k % 16);
    EXPECT_EQ(ca.exceeded, ca_in.exceeded);
    EXPECT_NEAR(ca.wheel_dq_2m, 0.612, 1e-3);
    EXPECT_NEAR(cb.track_shift_kN, 44.4, 0.05 + 1e-9);
    EXPECT_NEAR(cb.unloading_max, 0.31, 1e-3);
    EXPECT_EQ(s.counter, k % 16);
    EXPECT_EQ(s.level, monitor::AlertLevel::warning);
    EXPECT_NEAR(s.dq_max, 0.8123, 1e-4);
    EXPECT_EQ(s.wheel, 1);
    EXPECT_EQ(s.flags, r.flags);
    EXPECT_NEAR(s.dq_limit, 1.2, 1e-4);
    for (unsigned i = 0; i < 4; ++i) {
      EXPECT_NEAR(a.dq[i], dq[i], 1e-3);
      EXPECT_NEAR(b.dq[i], dq[4 + i], 1e-3);
      EXPECT_NEAR(f.sum_y_kN[i], sum_y_kN[i], 0.1);
    }
  }
}

TEST(OutputFrames, AlertAndHealthDecode) {
  OutputFrames out;
  can::DerailmentAlert a;
  a.level = monitor::AlertLevel::caution;
  a.dq = 0.55;
  a.wheel = wheel_code(6);
  a.reason = monitor::AlertReason::dq_predicted_ahead;
  a.time_to_limit_s = 7.5;
  a.safe_speed_kmh = 287.25;
  can::E2eReceiver ra, rh;
  can::DerailmentAlert m;
  ASSERT_TRUE(can::decode(out.alert(a), ra, m).accepted());
  EXPECT_EQ(m.level, monitor::AlertLevel::caution);
  EXPECT_EQ(m.reason, monitor::AlertReason::dq_predicted_ahead);
  EXPECT_EQ(m.wheel, 6);
  ASSERT_TRUE(m.time_to_limit_s.has_value());
  EXPECT_NEAR(*m.time_to_limit_s, 7.5, 0.05);
  EXPECT_NEAR(m.safe_speed_kmh, 287.25, 0.05 + 1e-9);  // 0.1 km/h resolution
  a.time_to_limit_s.reset();
  a.wheel = wheel_code(-1);
  ASSERT_TRUE(can::decode(out.alert(a), ra, m).accepted());
  EXPECT_FALSE(m.time_to_limit_s.has_value());
  EXPECT_EQ(m.wheel, can::kNoWheel);
  can::MonitorHealth h;
  ASSERT_TRUE(can::decode(out.health({3, 812, 42, 0}), rh, h).accepted());
  EXPECT_EQ(h.overruns, 3u);
  EXPECT_EQ(h.cycle_max_us, 812u);
  EXPECT_EQ(h.rejected_frames, 42u);
}
