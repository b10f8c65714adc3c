// The DDS feed plan (dds_input_feeder.hpp): which frames of a log go as TrackInput samples,
// which stay on CAN, which are dropped, and what each sample carries. No DDS, no bus.
#include "derail/hil/dds_input_feeder.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "derail/can/message_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/dds/can_conversion.hpp"

namespace derail::hil {
namespace {

candump::InterfaceName can0() {
  candump::InterfaceName n;
  n.assign("can0");
  return n;
}

candump::LoggedFrame logged(const can::CanFrame& f, std::int64_t t_ns) {
  return candump::from_can_frame(f, t_ns, can0());
}

TEST(DdsFeedPlan, InputFramesBecomeSamplesWithTheLatestOfAllThreeOthersStayOnCan) {
  std::vector<candump::LoggedFrame> log;
  can::VehicleMotion vm{250.0, 0.5, true, 0};
  log.push_back(logged(can::encode(vm).frame, 1'000));
  can::TrackGeometry tg{1.0 / 1500.0, 150.0, true, 0};
  log.push_back(logged(can::encode(tg).frame, 2'000));
  candump::LoggedFrame error_frame;  // a fault: stays on CAN
  error_frame.time_ns = 3'000;
  error_frame.iface = can0();
  error_frame.kind = candump::FrameKind::error;
  error_frame.id = 0x40;  // CAN_ERR_BUSOFF
  error_frame.len = 8;
  log.push_back(error_frame);
  vm.speed_kmh = 251.0;
  vm.counter = 1;
  can::CanFrame bad = can::encode(vm).frame;
  bad.data[0] ^= 0xFF;  // CRC broken: the monitor would reject it, so it has no DDS form
  log.push_back(logged(bad, 4'000));
  can::TrackPreview tp{800.0, 1.0 / 1200.0, 100.0, 0};
  log.push_back(logged(can::encode(tp).frame, 5'000));
  can::CanFrame other{0x555, 2, {1, 2}};
  log.push_back(logged(other, 6'000));

  const DdsFeedPlan plan = plan_dds_feed(log);
  ASSERT_EQ(plan.routes.size(), log.size());
  EXPECT_EQ(plan.routes, (std::vector<FrameRoute>{FrameRoute::dds, FrameRoute::dds, FrameRoute::can, FrameRoute::drop,
                                                  FrameRoute::dds, FrameRoute::can}));
  EXPECT_EQ(plan.input_frames, 4U);
  EXPECT_EQ(plan.rejected_input_frames, 1U);

  // First sample: speed only; geometry and preview not known yet.
  const dds::TrackInput& s0 = plan.samples[0];
  EXPECT_NEAR(s0.speed_kmh, 250.0, 0.01);  // CAN resolution
  EXPECT_TRUE(s0.speed_valid);
  EXPECT_FALSE(s0.geometry_valid);
  EXPECT_FALSE(s0.preview_valid);
  EXPECT_EQ(s0.sequence_number, 0U);
  // After the preview: all three, the speed still the last accepted one (250, not the bad 251).
  const dds::TrackInput& s4 = plan.samples[4];
  EXPECT_NEAR(s4.speed_kmh, 250.0, 0.01);
  EXPECT_NEAR(s4.curvature_per_m, 1.0 / 1500.0, 1e-7);
  EXPECT_NEAR(s4.cant_mm, 150.0, 1.0);
  EXPECT_TRUE(s4.geometry_valid);
  EXPECT_TRUE(s4.preview_valid);
  EXPECT_NEAR(s4.preview_distance_m, 800.0, 0.5);
  EXPECT_EQ(s4.sequence_number, 2U);  // one per published sample, none for the dropped frame
  // The sample converts back to the same CAN content the log carried.
  dds::CanInputMessages back;
  ASSERT_EQ(dds::to_can(s4, back), can::RejectReason::none);
  EXPECT_NEAR(back.motion.speed_kmh, 250.0, 0.01);
  EXPECT_NEAR(back.preview.distance_m, 800.0, 0.5);
}

}  // namespace
}  // namespace derail::hil
