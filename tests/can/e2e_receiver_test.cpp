// Every reject reason, counter wrap-around and loss counting, and "a rejected frame changes
// nothing": the decoded input state stays as it was.
#include "derail/can/e2e_receiver.hpp"

#include <gtest/gtest.h>

#include "derail/can/frame_codec.hpp"
#include "derail/can/input_decoder.hpp"
#include "derail/can/message_codec.hpp"

namespace derail::can {
namespace {

CanFrame motion_frame(std::uint8_t counter, double speed_kmh = 50.0) {
  return encode(VehicleMotion{speed_kmh, 0.5, true, counter}).frame;
}

// Re-seals a frame after a payload edit, so only the intended check can fail.
void reseal(CanFrame& frame, std::uint8_t data_id) { frame.data[0] = e2e_crc(frame, data_id); }

TEST(RejectReason, NamesAreDistinct) {
  EXPECT_EQ(to_string(RejectReason::none), "none");
  EXPECT_EQ(to_string(RejectReason::unknown_id), "unknown_id");
  EXPECT_EQ(to_string(RejectReason::wrong_dlc), "wrong_dlc");
  EXPECT_EQ(to_string(RejectReason::crc_mismatch), "crc_mismatch");
  EXPECT_EQ(to_string(RejectReason::counter_repeated), "counter_repeated");
  EXPECT_EQ(to_string(RejectReason::counter_skipped), "counter_skipped");
  EXPECT_EQ(to_string(RejectReason::signal_out_of_range), "signal_out_of_range");
  EXPECT_EQ(to_string(static_cast<RejectReason>(200)), "invalid");
}

TEST(E2eReceiver, CounterWrapsFromFifteenToZero) {
  E2eReceiver rx;
  VehicleMotion out{};
  for (int i = 0; i < 48; ++i) {
    const auto c = static_cast<std::uint8_t>((i + 12) % 16);  // ..., 14, 15, 0, 1, ...
    const DecodeResult r = decode(motion_frame(c), rx, out);
    ASSERT_TRUE(r.accepted()) << "counter " << int{c} << ": " << to_string(r.reason);
    EXPECT_EQ(r.lost_frames, 0);
    EXPECT_EQ(out.counter, c);
  }
  EXPECT_EQ(rx.accepted_count(), 48U);
  EXPECT_EQ(rx.total_reject_count(), 0U);
  EXPECT_EQ(rx.lost_frame_count(), 0U);
}

TEST(E2eReceiver, CheckIsPureAndClassifiesDeltas) {
  E2eReceiver rx(3);
  EXPECT_EQ(rx.check(9).reason, RejectReason::none);  // first frame: no reference yet
  rx.accept(14, 0);
  EXPECT_EQ(rx.check(14).reason, RejectReason::counter_repeated);
  EXPECT_EQ(rx.check(15).reason, RejectReason::none);
  EXPECT_EQ(rx.check(0).lost_frames, 1);  // 14 -> 0: one lost across the wrap
  EXPECT_EQ(rx.check(1).lost_frames, 2);
  EXPECT_EQ(rx.check(2).reason, RejectReason::counter_skipped);
  EXPECT_EQ(rx.check(13).reason, RejectReason::counter_skipped);  // backwards = far jump
  EXPECT_EQ(rx.last_counter(), 14);
  EXPECT_EQ(rx.accepted_count(), 1U);
}

TEST(E2eReceiver, OneLostFrameIsAcceptedAndCounted) {
  E2eReceiver rx;  // default: max delta 2
  VehicleMotion out{};
  ASSERT_TRUE(decode(motion_frame(14), rx, out).accepted());
  const DecodeResult r = decode(motion_frame(0), rx, out);  // 15 lost
  EXPECT_TRUE(r.accepted());
  EXPECT_EQ(r.lost_frames, 1);
  EXPECT_EQ(rx.lost_frame_count(), 1U);
  EXPECT_EQ(out.counter, 0);
}

TEST(E2eReceiver, EveryRejectReasonIsReportedAndCounted) {
  E2eReceiver rx;
  VehicleMotion state{};
  ASSERT_TRUE(decode(motion_frame(0, 80.0), rx, state).accepted());
  const VehicleMotion before = state;

  auto expect_reject = [&](const CanFrame& f, RejectReason reason) {
    const std::uint64_t n = rx.reject_count(reason);
    const DecodeResult r = decode(f, rx, state);
    EXPECT_EQ(r.reason, reason) << to_string(r.reason);
    EXPECT_EQ(rx.reject_count(reason), n + 1);
    EXPECT_EQ(state, before) << "a rejected frame changed the input state";
  };

  CanFrame unknown = motion_frame(1);
  unknown.id = 0x111;
  expect_reject(unknown, RejectReason::unknown_id);

  CanFrame short_frame = motion_frame(1);
  short_frame.dlc = 7;
  expect_reject(short_frame, RejectReason::wrong_dlc);

  CanFrame corrupted = motion_frame(1, 90.0);
  corrupted.data[3] ^= 0x04;  // one bit flipped in the speed
  expect_reject(corrupted, RejectReason::crc_mismatch);

  CanFrame wrong_data_id = motion_frame(1);
  reseal(wrong_data_id, 0x20);  // TrackGeometry's Data ID: a frame of another message
  expect_reject(wrong_data_id, RejectReason::crc_mismatch);

  expect_reject(motion_frame(0, 99.0), RejectReason::counter_repeated);

  // Reference is still 0 (rejects do not move it): 1 is in sequence.
  const std::uint8_t ref = rx.last_counter();
  EXPECT_EQ(ref, 0);

  // Out of range: a status frame with level 5 (raw range 0..3), correctly sealed.
  E2eReceiver status_rx;
  DerailmentStatus status{};
  ASSERT_TRUE(decode(encode(DerailmentStatus{monitor::AlertLevel::caution, 0.5, 2, 0, 0.8, 0}).frame, status_rx, status)
                  .accepted());
  const DerailmentStatus status_before = status;
  CanFrame bad_level = encode(DerailmentStatus{monitor::AlertLevel::caution, 0.9, 2, 0, 0.8, 1}).frame;
  bad_level.data[1] = static_cast<std::uint8_t>((bad_level.data[1] & 0x0F) | (5U << 4));
  reseal(bad_level, 0x90);
  EXPECT_EQ(decode(bad_level, status_rx, status).reason, RejectReason::signal_out_of_range);
  EXPECT_EQ(status, status_before);
  // Wheel code 9 is inside the 4-bit DBC range but not a wheel.
  CanFrame bad_wheel = encode(DerailmentStatus{monitor::AlertLevel::caution, 0.9, 2, 0, 0.8, 1}).frame;
  bad_wheel.data[4] = static_cast<std::uint8_t>((bad_wheel.data[4] & 0xF0) | 9U);
  reseal(bad_wheel, 0x90);
  EXPECT_EQ(decode(bad_wheel, status_rx, status).reason, RejectReason::signal_out_of_range);
  EXPECT_EQ(status, status_before);
  EXPECT_EQ(status_rx.reject_count(RejectReason::signal_out_of_range), 2U);
  // The range rejects did not move the counter reference: counter 2 shows one lost frame.
  const DecodeResult after =
      decode(encode(DerailmentStatus{monitor::AlertLevel::caution, 0.9, 2, 0, 0.8, 2}).frame, status_rx, status);
  EXPECT_TRUE(after.accepted());
  EXPECT_EQ(after.lost_frames, 1);

  // Skipped: 0 -> 5 is beyond the tolerated delta of 2.
  expect_reject(motion_frame(5, 70.0), RejectReason::counter_skipped);
  // ... and the receiver re-synchronised on 5, so 6 is accepted.
  const DecodeResult resync = decode(motion_frame(6, 71.0), rx, state);
  EXPECT_TRUE(resync.accepted());
  EXPECT_NEAR(state.speed_kmh, 71.0, 1e-9);

  EXPECT_EQ(rx.reject_count(RejectReason::unknown_id), 1U);
  EXPECT_EQ(rx.reject_count(RejectReason::wrong_dlc), 1U);
  EXPECT_EQ(rx.reject_count(RejectReason::crc_mismatch), 2U);
  EXPECT_EQ(rx.reject_count(RejectReason::counter_repeated), 1U);
  EXPECT_EQ(rx.reject_count(RejectReason::counter_skipped), 1U);
  EXPECT_EQ(rx.total_reject_count(), 6U);
  EXPECT_EQ(rx.accepted_count(), 2U);
}

TEST(E2eReceiver, StuckFrameIsRejectedEveryTime) {
  E2eReceiver rx;
  VehicleMotion out{};
  const CanFrame f = motion_frame(3);
  ASSERT_TRUE(decode(f, rx, out).accepted());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(decode(f, rx, out).reason, RejectReason::counter_repeated);
  EXPECT_EQ(rx.reject_count(RejectReason::counter_repeated), 10U);
}

TEST(E2eReceiver, ResetSequenceAcceptsAnyNextCounter) {
  E2eReceiver rx;
  VehicleMotion out{};
  ASSERT_TRUE(decode(motion_frame(3), rx, out).accepted());
  rx.reset_sequence();
  EXPECT_TRUE(decode(motion_frame(11), rx, out).accepted());
}

TEST(InputDecoder, RoutesByIdAndTouchesOnlyTheMatchingInput) {
  InputDecoder decoder;
  InputFrames state{};
  const auto r1 = decoder.decode(encode(VehicleMotion{120.0, 0.1, true, 0}).frame, state);
  EXPECT_EQ(r1.message, MessageId::vehicle_motion);
  EXPECT_TRUE(r1.result.accepted());
  const auto r2 = decoder.decode(encode(TrackGeometry{1e-3, 100.0, true, 0}).frame, state);
  EXPECT_EQ(r2.message, MessageId::track_geometry);
  const auto r3 = decoder.decode(encode(TrackPreview{250.0, -2e-3, 80.0, 0}).frame, state);
  EXPECT_EQ(r3.message, MessageId::track_preview);
  EXPECT_NEAR(state.motion.speed_kmh, 120.0, 1e-9);
  EXPECT_NEAR(state.geometry.curvature_per_m, 1e-3, 1e-12);
  EXPECT_NEAR(state.preview.distance_m, 250.0, 1e-9);

  const InputFrames before = state;
  const auto unknown = decoder.decode(encode(DerailmentStatus{}).frame, state);  // an output id
  EXPECT_EQ(unknown.message, std::nullopt);
  EXPECT_EQ(unknown.result.reason, RejectReason::unknown_id);
  CanFrame corrupted = encode(TrackGeometry{2e-3, 100.0, true, 1}).frame;
  corrupted.data[2] ^= 1;
  EXPECT_EQ(decoder.decode(corrupted, state).result.reason, RejectReason::crc_mismatch);
  EXPECT_EQ(state.motion, before.motion);
  EXPECT_EQ(state.geometry, before.geometry);
  EXPECT_EQ(state.preview, before.preview);
  EXPECT_EQ(decoder.unknown_id_count(), 1U);
  EXPECT_EQ(decoder.geometry_receiver().reject_count(RejectReason::crc_mismatch), 1U);
  EXPECT_EQ(decoder.total_reject_count(), 2U);
}

// A paired channel's record frames are no input: neither accepted into InputFrames nor counted as rejects.
TEST(InputDecoder, ChannelCheckFramesAreNotInputsNorRejects) {
  InputDecoder decoder;
  InputFrames state{};
  for (const monitor::PairRole role : {monitor::PairRole::master, monitor::PairRole::checker}) {
    const CanFrame frames[] = {encode(ChannelCheckTick{role, 1, 2, 3, 3}).frame,
                               encode(ChannelCheckInputs{role, 4, 5, 3}).frame,
                               encode(ChannelCheckResult{role, 6, 7, 3}).frame};
    for (const CanFrame& f : frames) {
      const InputDecodeResult r = decoder.decode(f, state);
      EXPECT_TRUE(r.not_an_input);
      EXPECT_EQ(r.message, std::nullopt);
      EXPECT_EQ(r.result.reason, RejectReason::none);
    }
  }
  EXPECT_EQ(decoder.channel_check_frame_count(), 6U);
  EXPECT_EQ(decoder.unknown_id_count(), 0U);
  EXPECT_EQ(decoder.total_reject_count(), 0U);
  const InputDecodeResult unknown = decoder.decode(CanFrame{.id = 0x243, .dlc = 8, .data = {}}, state);
  EXPECT_FALSE(unknown.not_an_input);
  EXPECT_EQ(unknown.result.reason, RejectReason::unknown_id);
}

}  // namespace
}  // namespace derail::can
