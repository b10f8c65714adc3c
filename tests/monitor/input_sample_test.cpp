// The monitor judges an input the same way whatever carried it: the core's ranges equal the
// interface's (io/derail.dbc, in SI units), a sample outside them is rejected whole and counted,
// and a DDS track-input sample reaches the monitor as the same values a CAN frame carries.
#include "derail/monitor/input_sample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "derail/can/frame_set.hpp"
#include "derail/linux_port/dds_samples.hpp"
#include "derail/model/physical_constants.hpp"
#include "monitor_support.hpp"

namespace derail::monitor {
namespace {

void expect_range(InputRange r, const can::SignalDescriptor& s, double to_si) {
  EXPECT_EQ(r.min, s.min * to_si) << s.name;
  EXPECT_EQ(r.max, s.max * to_si) << s.name;
}

TEST(InputSample, TheCoresRangesAreTheDbcSignalRangesInSiUnits) {
  namespace vm = can::vehicle_motion;
  namespace tg = can::track_geometry;
  namespace tp = can::track_preview;
  EXPECT_EQ(kInputRanges.speed_mps.min, model::kmh_to_mps(vm::kSignals[vm::speed_kmh].min));
  EXPECT_EQ(kInputRanges.speed_mps.max, model::kmh_to_mps(vm::kSignals[vm::speed_kmh].max));
  expect_range(kInputRanges.accel_mps2, vm::kSignals[vm::accel_mps2], 1.0);
  expect_range(kInputRanges.curvature_per_m, tg::kSignals[tg::curvature_per_m], 1.0);
  expect_range(kInputRanges.cant_m, tg::kSignals[tg::cant_mm], 1e-3);
  expect_range(kInputRanges.preview_distance_m, tp::kSignals[tp::distance_m], 1.0);
  expect_range(kInputRanges.preview_curvature_per_m, tp::kSignals[tp::curvature_per_m], 1.0);
  expect_range(kInputRanges.preview_cant_m, tp::kSignals[tp::cant_mm], 1e-3);
}

TEST(InputSample, OneValueOutOfRangeRejectsTheWholeSampleAndIsCounted) {
  Monitor m(test::default_settings(), nullptr);
  InputSample s;
  s.motion = MotionInput{50.0, 0.0, true};
  s.geometry = GeometryInput{1.0 / 1500.0, 0.7, true};  // 700 mm: beyond the interface's 655.35 mm
  m.receive(s, 1'000'000'000);
  EXPECT_EQ(m.counters().inputs_received, 1U);
  EXPECT_EQ(m.counters().inputs_rejected, 1U);
  const TickReport& r = m.tick(1'000'000'000);
  EXPECT_NE(r.flags & status_flag::frames_rejected_last_second, 0);
  EXPECT_EQ(r.speed_mps, 0.0) << "the speed of a rejected sample was taken";
  s.geometry->cant_m = 0.15;
  m.receive(s, 1'005'000'000);
  EXPECT_EQ(m.counters().inputs_rejected, 1U);
  EXPECT_EQ(m.tick(1'005'000'000).speed_mps, 50.0);
  InputSample nan;
  nan.preview = PreviewInputSample{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
  m.receive(nan, 1'010'000'000);
  EXPECT_EQ(m.counters().inputs_rejected, 2U);
}

TEST(InputSample, ADdsTrackInputCarriesTheValuesACanFrameCarries) {
  dds::TrackInput in{};
  in.speed_kmh = 180.0;
  in.accel_mps2 = -0.25;
  in.speed_valid = true;
  in.curvature_per_m = -1.0 / 1200.0;
  in.cant_mm = 110.0;
  in.geometry_valid = false;
  in.preview_distance_m = 850.0;
  in.preview_curvature_per_m = 1.0 / 900.0;
  in.preview_cant_mm = 150.0;
  in.preview_valid = true;
  in.quality_class = 2;
  in.quality_valid = false;
  const InputSample s = linux_port::input_sample(in);
  ASSERT_TRUE(s.motion && s.geometry && s.preview);
  EXPECT_EQ(s.motion->speed_mps, model::kmh_to_mps(180.0));  // as CanInputEdge converts
  EXPECT_EQ(s.motion->accel_mps2, -0.25);
  EXPECT_TRUE(s.motion->valid);
  EXPECT_EQ(s.geometry->cant_m, 110.0 * 1e-3);
  EXPECT_FALSE(s.geometry->valid);
  EXPECT_EQ(s.preview->distance_m, 850.0);
  EXPECT_EQ(s.preview->cant_m, 150.0 * 1e-3);
  EXPECT_FALSE(s.quality.has_value()) << "a class the sender marks not valid is not carried";
  in.preview_valid = false;
  EXPECT_FALSE(linux_port::input_sample(in).preview.has_value());
}

TEST(InputSample, TheDdsStatusSampleIsTheTicksReportUnrounded) {
  CanMonitor m(test::default_settings(), nullptr);
  test::InputFeeder feed;
  feed.speed_kmh = 123.456;  // not a multiple of the CAN signal's 0.01 km/h: DDS carries the report's own
  TickFrames frames;
  const TickReport* r = nullptr;
  for (long k = 0; k < 400; ++k) {
    feed.feed(m, k, test::tick_ns(k));
    r = &m.tick(test::tick_ns(k), frames);
  }
  const dds::DerailmentStatus s = linux_port::status_sample(*r, {7, r->time_ns});
  EXPECT_EQ(s.sequence_number, 7U);
  EXPECT_EQ(s.dq_max, r->dq_processed_max);
  EXPECT_EQ(s.flags, r->flags);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(s.dq[i], r->wheel_dq[i]) << i;
  EXPECT_EQ(s.sum_y_kn[0], r->wheelset_sum_y_N[0] * 1e-3);
  EXPECT_EQ(s.critical_dq, r->critical_dq);
  const dds::DerailmentAlert a = linux_port::alert_sample(*r, {7, r->time_ns});
  EXPECT_EQ(a.safe_speed_kmh, r->safe_speed_kmh);
  EXPECT_EQ(a.time_to_limit_s, -1.0) << "no time to a limit: -1";
}

}  // namespace
}  // namespace derail::monitor

namespace derail::monitor {
namespace {

// A speed in range with an acceleration beyond its range is out of range as a whole.
TEST(InputSample, AnAccelerationOutsideItsRangeFailsTheRanges) {
  InputSample s;
  s.motion = MotionInput{10.0, kInputRanges.accel_mps2.max + 1.0, true};
  EXPECT_FALSE(within_ranges(s));
  s.motion->accel_mps2 = kInputRanges.accel_mps2.max;
  EXPECT_TRUE(within_ranges(s));
}

}  // namespace
}  // namespace derail::monitor
