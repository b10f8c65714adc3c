// CAN typed messages <-> DDS samples: same values, same units, CAN range checks on DDS inputs;
// the one derail_track_input sample <-> the four CAN input messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "derail/can/frame_set.hpp"
#include "derail/dds/can_conversion.hpp"

namespace derail::dds {
namespace {

TrackInput valid_input() {
  return {.sequence_number = 25,
          .time_ns = 123456789,
          .speed_kmh = 160.25,
          .accel_mps2 = -1.5,
          .speed_valid = true,
          .curvature_per_m = -0.002,
          .cant_mm = 110.5,
          .geometry_valid = true,
          .preview_distance_m = 500.5,
          .preview_curvature_per_m = 0.001,
          .preview_cant_mm = 90,
          .preview_valid = true,
          .quality_class = 2,
          .quality_valid = true};
}

// One derail_track_input sample is the four CAN input messages, 0x110 + 0x120 + 0x121 + 0x122.
TEST(CanConversion, TrackInputFillsTheFourCanInputMessages) {
  CanInputMessages can;
  ASSERT_EQ(to_can(valid_input(), can), can::RejectReason::none);
  EXPECT_EQ(can.motion,
            (can::VehicleMotion{.speed_kmh = 160.25, .accel_mps2 = -1.5, .valid = true, .counter = 25 % 16}));
  EXPECT_EQ(can.geometry,
            (can::TrackGeometry{.curvature_per_m = -0.002, .cant_mm = 110.5, .valid = true, .counter = 25 % 16}));
  EXPECT_EQ(can.preview,
            (can::TrackPreview{.distance_m = 500.5, .curvature_per_m = 0.001, .cant_mm = 90, .counter = 25 % 16}));
  EXPECT_TRUE(can.preview_valid);
  EXPECT_EQ(can.quality, (can::TrackQuality{.quality_class = 2, .counter = 25 % 16}));
  EXPECT_TRUE(can.quality_valid);
}

// Any class byte passes: whether the map holds it is the monitor's to judge (an input error it
// reports), as on CAN, where TQ_Class takes every byte too.
TEST(CanConversion, EveryQualityClassByteIsCarried) {
  for (const int code : {0, 1, 2, 3, 16, 31, 32, 255}) {
    TrackInput in = valid_input();
    in.quality_class = static_cast<std::uint8_t>(code);
    CanInputMessages can;
    ASSERT_EQ(to_can(in, can), can::RejectReason::none) << code;
    EXPECT_EQ(can.quality.quality_class, code);
    EXPECT_EQ(to_dds(can, {.sequence_number = in.sequence_number, .time_ns = in.time_ns}).quality_class, code);
  }
}

TEST(CanConversion, EachValidityFlagMapsOnItsOwn) {
  for (int bits = 0; bits < 16; ++bits) {
    TrackInput in = valid_input();
    in.speed_valid = (bits & 1) != 0;
    in.geometry_valid = (bits & 2) != 0;
    in.preview_valid = (bits & 4) != 0;
    in.quality_valid = (bits & 8) != 0;
    CanInputMessages can;
    ASSERT_EQ(to_can(in, can), can::RejectReason::none);
    EXPECT_EQ(can.motion.valid, in.speed_valid) << bits;
    EXPECT_EQ(can.geometry.valid, in.geometry_valid) << bits;
    EXPECT_EQ(can.preview_valid, in.preview_valid) << bits;
    EXPECT_EQ(can.quality_valid, in.quality_valid) << bits;
    const TrackInput back = to_dds(can, {.sequence_number = in.sequence_number, .time_ns = in.time_ns});
    EXPECT_EQ(back.speed_valid, in.speed_valid) << bits;
    EXPECT_EQ(back.geometry_valid, in.geometry_valid) << bits;
    EXPECT_EQ(back.preview_valid, in.preview_valid) << bits;
    EXPECT_EQ(back.quality_valid, in.quality_valid) << bits;
  }
}

TEST(CanConversion, FourCanInputMessagesBuildOneTrackInput) {
  const CanInputMessages can{.motion = {.speed_kmh = 160.25, .accel_mps2 = -1.5, .valid = true, .counter = 9},
                             .geometry = {.curvature_per_m = -0.002, .cant_mm = 110.5, .valid = false, .counter = 9},
                             .preview = {.distance_m = 500.5, .curvature_per_m = 0.001, .cant_mm = 90, .counter = 9},
                             .preview_valid = true,
                             .quality = {.quality_class = 17, .counter = 9},
                             .quality_valid = true};
  const TrackInput dds = to_dds(can, {.sequence_number = 41, .time_ns = -7});
  EXPECT_EQ(dds.sequence_number, 41U);
  EXPECT_EQ(dds.time_ns, -7);
  EXPECT_EQ(dds.speed_kmh, 160.25);
  EXPECT_EQ(dds.accel_mps2, -1.5);
  EXPECT_TRUE(dds.speed_valid);
  EXPECT_EQ(dds.curvature_per_m, -0.002);
  EXPECT_EQ(dds.cant_mm, 110.5);
  EXPECT_FALSE(dds.geometry_valid);
  EXPECT_EQ(dds.preview_distance_m, 500.5);
  EXPECT_EQ(dds.preview_curvature_per_m, 0.001);
  EXPECT_EQ(dds.preview_cant_mm, 90);
  EXPECT_TRUE(dds.preview_valid);
  EXPECT_EQ(dds.quality_class, 17);
  EXPECT_TRUE(dds.quality_valid);

  CanInputMessages back;
  ASSERT_EQ(to_can(dds, back), can::RejectReason::none);
  EXPECT_EQ(back, can);  // counter 41 % 16 == 9
}

// The DBC range limits themselves (from the frame set table) are accepted, low and high.
TEST(CanConversion, EdgeValuesOfEveryInputSignalAreAccepted) {
  namespace vm = can::vehicle_motion;
  namespace tg = can::track_geometry;
  namespace tp = can::track_preview;
  TrackInput low = valid_input();
  low.speed_kmh = vm::kSignals[vm::speed_kmh].min;
  low.accel_mps2 = vm::kSignals[vm::accel_mps2].min;
  low.curvature_per_m = tg::kSignals[tg::curvature_per_m].min;
  low.cant_mm = tg::kSignals[tg::cant_mm].min;
  low.preview_distance_m = tp::kSignals[tp::distance_m].min;
  low.preview_curvature_per_m = tp::kSignals[tp::curvature_per_m].min;
  low.preview_cant_mm = tp::kSignals[tp::cant_mm].min;
  CanInputMessages out;
  ASSERT_EQ(to_can(low, out), can::RejectReason::none);
  EXPECT_EQ(to_dds(out, {.sequence_number = low.sequence_number, .time_ns = low.time_ns}).preview_cant_mm, 0);

  TrackInput high = valid_input();
  high.speed_kmh = vm::kSignals[vm::speed_kmh].max;
  high.accel_mps2 = vm::kSignals[vm::accel_mps2].max;
  high.curvature_per_m = tg::kSignals[tg::curvature_per_m].max;
  high.cant_mm = tg::kSignals[tg::cant_mm].max;
  high.preview_distance_m = tp::kSignals[tp::distance_m].max;
  high.preview_curvature_per_m = tp::kSignals[tp::curvature_per_m].max;
  high.preview_cant_mm = tp::kSignals[tp::cant_mm].max;
  ASSERT_EQ(to_can(high, out), can::RejectReason::none);
  EXPECT_EQ(out.motion.speed_kmh, 655.35);
  EXPECT_EQ(out.preview.distance_m, 32767.5);
  EXPECT_EQ(out.preview.cant_mm, 255);
}

// All or nothing: one value out of range (or not finite) rejects the whole sample, whatever
// its part's validity, and none of the three messages is touched.
TEST(CanConversion, OutOfRangeOrNonFiniteInputIsRejectedWithoutTouchingTheOutput) {
  CanInputMessages untouched;
  ASSERT_EQ(to_can(valid_input(), untouched), can::RejectReason::none);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* name;
    double TrackInput::*field;
    double value;
  };
  const Case cases[] = {
      {"speed low", &TrackInput::speed_kmh, -0.01},
      {"speed high", &TrackInput::speed_kmh, 655.36},
      {"speed NaN", &TrackInput::speed_kmh, kNaN},
      {"speed inf", &TrackInput::speed_kmh, kInf},
      {"accel low", &TrackInput::accel_mps2, -32.769},
      {"accel NaN", &TrackInput::accel_mps2, kNaN},
      {"curvature high", &TrackInput::curvature_per_m, 0.9},
      {"curvature -inf", &TrackInput::curvature_per_m, -kInf},
      {"cant low", &TrackInput::cant_mm, -1},
      {"cant NaN", &TrackInput::cant_mm, kNaN},
      {"preview distance high", &TrackInput::preview_distance_m, 32768},
      {"preview distance low", &TrackInput::preview_distance_m, -0.5},
      {"preview curvature low", &TrackInput::preview_curvature_per_m, -0.9},
      {"preview cant high", &TrackInput::preview_cant_mm, 256},
      {"preview cant NaN", &TrackInput::preview_cant_mm, kNaN},
  };
  for (const Case& c : cases) {
    for (const bool part_valid : {true, false}) {
      TrackInput in = valid_input();
      in.sequence_number = 3;  // a different counter: a partial update would show
      in.speed_valid = in.geometry_valid = in.preview_valid = part_valid;
      in.*c.field = c.value;
      CanInputMessages out = untouched;
      EXPECT_EQ(to_can(in, out), can::RejectReason::signal_out_of_range) << c.name;
      EXPECT_EQ(out, untouched) << c.name;
    }
  }
}

TEST(CanConversion, StatusJoinsTheCanMessagesByWheelIndex) {
  const can::DerailmentStatus status{.level = monitor::AlertLevel::warning,
                                     .dq_max = 0.85,
                                     .wheel = 6,
                                     .flags = monitor::status_flag::dds_input_lost,
                                     .dq_limit = 0.8,
                                     .counter = 4};
  const can::DerailmentWheelsA a{.dq = {0.1, 0.2, 0.3, 0.4}, .counter = 4};
  const can::DerailmentWheelsB b{.dq = {0.5, 0.6, 0.85, 0.7}, .counter = 4};
  const can::AxleForces axles{.sum_y_kN = {10, -20, 30.5, -40.5}, .counter = 4};
  const can::DerailmentCriteriaA ca{.exceeded = 0x82,
                                    .wheel_dq_2m = 0.81,
                                    .wheel_dq_sustained = 0.7,
                                    .wheel_lv_5ft = 0.6,
                                    .truck_side_lv_5ft = 0.4,
                                    .counter = 4};
  const can::DerailmentCriteriaB cb{.track_shift_kN = 44.1,
                                    .axle_lateral_ratio = 0.42,
                                    .wheel_unloading_5ft = 0.3,
                                    .weinstock_sum = 1.1,
                                    .unloading_max = 0.35,
                                    .counter = 4};
  const can::DerailmentLimits limits{.caution_dq = 0.65,
                                     .warning_dq = 0.8,
                                     .critical_dq = 1.2,
                                     .wheel_nadal = 0.95,
                                     .weinstock_limit = 1.45,
                                     .track_shift_kN = 43.4,
                                     .counter = 4};
  const can::TrackQualityInForce quality{
      .quality_class = 9, .from_bus = true, .not_held = true, .not_held_frames = 3, .counter = 4};
  const DerailmentStatus dds =
      to_dds(CanStatusMessages{status, a, b, axles, ca, cb, limits, quality}, {.sequence_number = 20, .time_ns = 5});
  EXPECT_EQ(dds.track_quality, 9);
  EXPECT_TRUE(dds.track_quality_from_bus);
  EXPECT_TRUE(dds.track_quality_not_held);
  EXPECT_EQ(dds.track_quality_not_held_frames, 3U);
  EXPECT_EQ(dds.criteria_exceeded, 0x82);
  EXPECT_EQ(dds.track_shift_kn, 44.1);
  EXPECT_EQ(dds.track_shift_limit_kn, 43.4);
  EXPECT_EQ(dds.wheel_nadal_limit, 0.95);
  EXPECT_EQ(dds.level, derail_ALERT_WARNING);
  EXPECT_EQ(dds.dq[0], 0.1);   // 1L
  EXPECT_EQ(dds.dq[3], 0.4);   // 2R
  EXPECT_EQ(dds.dq[6], 0.85);  // 4L
  EXPECT_EQ(dds.sum_y_kn[3], -40.5);
  EXPECT_EQ(dds.flags, monitor::status_flag::dds_input_lost);
  EXPECT_EQ(dds.time_ns, 5);

  const CanStatusMessages back = to_can(dds);
  EXPECT_EQ(back.status, status);  // counter 20 % 16 == 4
  EXPECT_EQ(back.wheels_a, a);
  EXPECT_EQ(back.wheels_b, b);
  EXPECT_EQ(back.axles, axles);
  EXPECT_EQ(back.criteria_a, ca);
  EXPECT_EQ(back.criteria_b, cb);
  EXPECT_EQ(back.limits, limits);
  EXPECT_EQ(back.quality, quality);
}

TEST(CanConversion, AlertTimeToLimitNoneIsNegative) {
  can::DerailmentAlert alert{.level = monitor::AlertLevel::caution,
                             .dq = 0.66,
                             .wheel = 0,
                             .reason = monitor::AlertReason::inputs_lost,
                             .time_to_limit_s = std::nullopt,
                             .safe_speed_kmh = 95.5,
                             .counter = 2};
  DerailmentAlert dds = to_dds(alert, {.sequence_number = 2, .time_ns = 0});
  EXPECT_LT(dds.time_to_limit_s, 0);
  EXPECT_EQ(dds.reason, derail_REASON_INPUTS_LOST);
  EXPECT_EQ(to_can(dds), alert);

  alert.time_to_limit_s = 4.2;
  alert.reason = monitor::AlertReason::dq_predicted_ahead;
  dds = to_dds(alert, {.sequence_number = 2, .time_ns = 0});
  EXPECT_EQ(dds.time_to_limit_s, 4.2);
  EXPECT_EQ(to_can(dds), alert);
}

TEST(CanConversion, EveryReasonCrossesBothWays) {
  for (const monitor::AlertReason reason : monitor::kAlertReasons) {
    const can::DerailmentAlert alert{.level = monitor::AlertLevel::warning,
                                     .dq = 0.9,
                                     .wheel = 3,
                                     .reason = reason,
                                     .time_to_limit_s = std::nullopt,
                                     .safe_speed_kmh = 200.0,
                                     .counter = 1};
    const DerailmentAlert dds = to_dds(alert, {.sequence_number = 1, .time_ns = 0});
    EXPECT_EQ(static_cast<int>(dds.reason), static_cast<int>(reason));
    EXPECT_EQ(to_can(dds).reason, reason);
  }
  for (const monitor::SafeSpeedSource source : monitor::kSafeSpeedSources) {
    can::DerailmentAlert alert{};
    alert.safe_speed_source = source;
    EXPECT_EQ(to_can(to_dds(alert, {.sequence_number = 0, .time_ns = 0})).safe_speed_source, source);
  }
}

TEST(CanConversion, UnknownLevelFromAForeignSenderIsTreatedAsCritical) {
  DerailmentAlert dds{};
  const int nine = 9;  // written as bytes: a cast would be unspecified in C++
  std::memcpy(&dds.level, &nine, sizeof nine);
  EXPECT_EQ(to_can(dds).level, monitor::AlertLevel::critical);
}

TEST(CanConversion, HealthCarriesTheExtras) {
  const can::MonitorHealth health{.overruns = 3,
                                  .cycle_max_us = 800,
                                  .rejected_frames = 100000,
                                  .counter = 0,
                                  .fault = monitor::MonitorFault::curving_map_rejected};
  const MonitorHealth dds = to_dds(health, {.cycle_p50_us = 30, .cycle_p99_us = 90, .dds_input_lost = 2},
                                   {.sequence_number = 16, .time_ns = 0});
  EXPECT_EQ(dds.rejected_frames, 100000U);  // not clamped: DDS has room
  EXPECT_EQ(dds.cycle_p50_us, 30U);
  EXPECT_EQ(dds.cycle_p99_us, 90U);
  EXPECT_EQ(dds.dds_input_lost, 2U);
  EXPECT_EQ(dds.fault, 1U);
  EXPECT_EQ(to_can(dds), health);
}

}  // namespace
}  // namespace derail::dds
